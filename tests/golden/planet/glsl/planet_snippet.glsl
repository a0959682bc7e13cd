/* texanim GLSL snippet ta (exact mode: the reference noise): generated, do not edit.
 * GLSL ES 3.00 or GLSL 3.30: paste at file scope, then call
 *   highp float ta_value(highp vec3 P, highp float ntime)  the texture value
 *   highp vec3  ta_color(highp vec3 P, highp float ntime)  its linear RGB colour
 * with ntime the normalised time in [0,1]. Every name starts with ta_; the
 * exposed parameters are uniforms the host sets. Needs highp floats. */

#if defined(GL_ES) && !defined(GL_FRAGMENT_PRECISION_HIGH)
#error "texanim needs highp floats in fragment shaders"
#endif

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float ta_perm0(highp float ta_v9)
{
    highp float ta_imod10 = ta_v9 - 289.0 * floor((ta_v9 + 0.5) / 289.0);
    highp float ta_mul11 = (34.0 * ta_imod10 + 10.0) * ta_imod10;
    return ta_mul11 - 289.0 * floor((ta_mul11 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float ta_fade1(highp float ta_t13)
{
    return ta_t13 * ta_t13 * ta_t13 * (ta_t13 * (ta_t13 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float ta_lerp2(highp float ta_t15, highp float ta_a16, highp float ta_b17)
{
    return ta_a16 + ta_t15 * (ta_b17 - ta_a16);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float ta_cell3(highp float ta_v19, highp float ta_sm20)
{
    highp float ta_add21 = floor(ta_v19) + ta_sm20;
    highp float ta_sub22 = ta_add21 - 289.0 * floor(ta_add21 * 0.0034602076124567475);
    highp float ta_sellt23 = ta_sub22 < 0.0 ? ta_sub22 + 289.0 : ta_sub22;
    return ta_sellt23 < 288.5 ? ta_sellt23 : ta_sellt23 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
highp float ta_grad4(highp float ta_h25, highp float ta_x26, highp float ta_y27, highp float ta_z28)
{
    highp float ta_imod29 = ta_h25 - 16.0 * floor((ta_h25 + 0.5) / 16.0);
    highp float ta_imod30 = ta_imod29 - 2.0 * floor((ta_imod29 + 0.5) / 2.0);
    highp float ta_sellt31 = ta_imod29 < 7.5 ? ta_x26 : ta_y27;
    highp float ta_floor32 = floor(ta_imod29 * 0.5);
    highp float ta_sellt33 = ta_imod29 < 3.5 ? ta_y27 : (ta_imod29 < 11.5 ? ta_z28 : (ta_imod30 < 0.5 ? ta_x26 : ta_z28));
    return (ta_imod30 < 0.5 ? ta_sellt31 : -ta_sellt31) + (ta_floor32 - 2.0 * floor((ta_floor32 + 0.5) / 2.0) < 0.5 ? ta_sellt33 : -ta_sellt33);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
highp float ta_snoise5(highp float ta_x35, highp float ta_y36, highp float ta_z37, highp float ta_sm38)
{
    highp float ta_sub39 = ta_z37 - floor(ta_z37);
    highp float ta_sub40 = ta_y36 - floor(ta_y36);
    highp float ta_fade41 = ta_fade1(ta_sub40);
    highp float ta_sub42 = ta_x35 - floor(ta_x35);
    highp float ta_fade43 = ta_fade1(ta_sub42);
    highp float ta_cell44 = ta_cell3(ta_x35, ta_sm38);
    highp float ta_cell45 = ta_cell3(ta_y36, ta_sm38);
    highp float ta_add46 = ta_perm0(ta_cell44) + ta_cell45;
    highp float ta_cell47 = ta_cell3(ta_z37, ta_sm38);
    highp float ta_add48 = ta_perm0(ta_add46) + ta_cell47;
    highp float ta_add49 = ta_perm0(ta_cell44 + 1.0) + ta_cell45;
    highp float ta_add50 = ta_perm0(ta_add49) + ta_cell47;
    highp float ta_sub51 = ta_sub42 - 1.0;
    highp float ta_add52 = ta_perm0(ta_add46 + 1.0) + ta_cell47;
    highp float ta_sub53 = ta_sub40 - 1.0;
    highp float ta_add54 = ta_perm0(ta_add49 + 1.0) + ta_cell47;
    highp float ta_sub55 = ta_sub39 - 1.0;
    highp float ta_lerp56 = ta_lerp2(ta_fade41, ta_lerp2(ta_fade43, ta_grad4(ta_perm0(ta_add48 + 1.0), ta_sub42, ta_sub40, ta_sub55), ta_grad4(ta_perm0(ta_add50 + 1.0), ta_sub51, ta_sub40, ta_sub55)), ta_lerp2(ta_fade43, ta_grad4(ta_perm0(ta_add52 + 1.0), ta_sub42, ta_sub53, ta_sub55), ta_grad4(ta_perm0(ta_add54 + 1.0), ta_sub51, ta_sub53, ta_sub55)));
    return 0.96 * ta_lerp2(ta_fade1(ta_sub39), ta_lerp2(ta_fade41, ta_lerp2(ta_fade43, ta_grad4(ta_perm0(ta_add48), ta_sub42, ta_sub40, ta_sub39), ta_grad4(ta_perm0(ta_add50), ta_sub51, ta_sub40, ta_sub39)), ta_lerp2(ta_fade43, ta_grad4(ta_perm0(ta_add52), ta_sub42, ta_sub53, ta_sub39), ta_grad4(ta_perm0(ta_add54), ta_sub51, ta_sub53, ta_sub39))), ta_lerp56);
}

highp float ta_value(highp vec3 ta_P, highp float ntime)
{
    highp float ta_clamp58 = min(max(ntime, 0.0), 1.0);
    highp vec3 ta_vadd59 = ta_P * 1.5 + vec3(0.3, 0.1, 0.7);
    highp float ta_add60 = 0.5 + 0.2 * ta_clamp58;
    highp vec3 ta_vscale61 = ta_vadd59 * 2.0;
    highp float ta_mul62 = ta_add60 * ta_add60;
    highp vec3 ta_vscale63 = ta_vadd59 * 4.0;
    highp float ta_add64 = ta_snoise5(ta_vadd59.x, ta_vadd59.y, ta_vadd59.z, 0.0) + ta_add60 * ta_snoise5(ta_vscale61.x, ta_vscale61.y, ta_vscale61.z, 1.0) + ta_mul62 * ta_snoise5(ta_vscale63.x, ta_vscale63.y, ta_vscale63.z, 2.0);
    highp float ta_mul65 = ta_mul62 * ta_add60;
    highp vec3 ta_vscale66 = ta_vadd59 * 8.0;
    highp float ta_mul67 = ta_mul65 * ta_add60;
    highp vec3 ta_vscale68 = ta_vadd59 * 16.0;
    highp float ta_mul69 = ta_mul67 * ta_add60;
    highp vec3 ta_vscale70 = ta_vadd59 * 32.0;
    highp float ta_add71 = ta_add64 + ta_mul65 * ta_snoise5(ta_vscale66.x, ta_vscale66.y, ta_vscale66.z, 3.0) + ta_mul67 * ta_snoise5(ta_vscale68.x, ta_vscale68.y, ta_vscale68.z, 4.0) + ta_mul69 * ta_snoise5(ta_vscale70.x, ta_vscale70.y, ta_vscale70.z, 5.0);
    highp float ta_mul72 = ta_mul69 * ta_add60;
    highp vec3 ta_vscale73 = ta_vadd59 * 64.0;
    highp vec3 ta_vscale74 = ta_vadd59 * 128.0;
    highp float ta_mul75 = 0.5 * (2.5 + (-1.25) * pow(ta_clamp58, 2.0)) * (ta_add71 + ta_mul72 * ta_snoise5(ta_vscale73.x, ta_vscale73.y, ta_vscale73.z, 6.0) + ta_mul72 * ta_add60 * ta_snoise5(ta_vscale74.x, ta_vscale74.y, ta_vscale74.z, 7.0));
    highp float ta_v6 = 0.5 + ta_mul75;
    return ta_v6;
}

highp vec3 ta_color(highp vec3 ta_P, highp float ntime)
{
    highp float ta_clamp77 = min(max(ntime, 0.0), 1.0);
    highp vec3 ta_vadd78 = ta_P * 1.5 + vec3(0.3, 0.1, 0.7);
    highp float ta_add79 = 0.5 + 0.2 * ta_clamp77;
    highp vec3 ta_vscale80 = ta_vadd78 * 2.0;
    highp float ta_mul81 = ta_add79 * ta_add79;
    highp vec3 ta_vscale82 = ta_vadd78 * 4.0;
    highp float ta_add83 = ta_snoise5(ta_vadd78.x, ta_vadd78.y, ta_vadd78.z, 0.0) + ta_add79 * ta_snoise5(ta_vscale80.x, ta_vscale80.y, ta_vscale80.z, 1.0) + ta_mul81 * ta_snoise5(ta_vscale82.x, ta_vscale82.y, ta_vscale82.z, 2.0);
    highp float ta_mul84 = ta_mul81 * ta_add79;
    highp vec3 ta_vscale85 = ta_vadd78 * 8.0;
    highp float ta_mul86 = ta_mul84 * ta_add79;
    highp vec3 ta_vscale87 = ta_vadd78 * 16.0;
    highp float ta_mul88 = ta_mul86 * ta_add79;
    highp vec3 ta_vscale89 = ta_vadd78 * 32.0;
    highp float ta_add90 = ta_add83 + ta_mul84 * ta_snoise5(ta_vscale85.x, ta_vscale85.y, ta_vscale85.z, 3.0) + ta_mul86 * ta_snoise5(ta_vscale87.x, ta_vscale87.y, ta_vscale87.z, 4.0) + ta_mul88 * ta_snoise5(ta_vscale89.x, ta_vscale89.y, ta_vscale89.z, 5.0);
    highp float ta_mul91 = ta_mul88 * ta_add79;
    highp vec3 ta_vscale92 = ta_vadd78 * 64.0;
    highp vec3 ta_vscale93 = ta_vadd78 * 128.0;
    highp float ta_mul94 = 0.5 * (2.5 + (-1.25) * pow(ta_clamp77, 2.0)) * (ta_add90 + ta_mul91 * ta_snoise5(ta_vscale92.x, ta_vscale92.y, ta_vscale92.z, 6.0) + ta_mul91 * ta_add79 * ta_snoise5(ta_vscale93.x, ta_vscale93.y, ta_vscale93.z, 7.0));
    highp float ta_mul95 = 8.0 * min(max(0.5 + ta_mul94, 0.0), 1.0);
    highp float ta_min96 = min(floor(ta_mul95), 7.0);
    highp vec3 ta_vsellt97 = ta_min96 < 4.0 ? (ta_min96 < 2.0 ? (ta_min96 < 1.0 ? vec3(0.01, 0.02, 0.15) : vec3(0.01, 0.06, 0.3)) : (ta_min96 < 3.0 ? vec3(0.02, 0.15, 0.45) : vec3(0.08, 0.35, 0.6))) : (ta_min96 < 6.0 ? (ta_min96 < 5.0 ? vec3(0.76, 0.7, 0.45) : vec3(0.15, 0.45, 0.1)) : (ta_min96 < 7.0 ? vec3(0.05, 0.28, 0.05) : vec3(0.4, 0.3, 0.2)));
    highp vec3 ta_rgb7 = (ta_vsellt97 * (-1.0) + (ta_min96 < 4.0 ? (ta_min96 < 2.0 ? (ta_min96 < 1.0 ? vec3(0.01, 0.06, 0.3) : vec3(0.02, 0.15, 0.45)) : (ta_min96 < 3.0 ? vec3(0.08, 0.35, 0.6) : vec3(0.76, 0.7, 0.45))) : (ta_min96 < 6.0 ? (ta_min96 < 5.0 ? vec3(0.15, 0.45, 0.1) : vec3(0.05, 0.28, 0.05)) : (ta_min96 < 7.0 ? vec3(0.4, 0.3, 0.2) : vec3(0.95, 0.95, 0.95))))) * (ta_mul95 - ta_min96) + ta_vsellt97;
    return ta_rgb7;
}

