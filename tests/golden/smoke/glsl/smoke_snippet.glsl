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
    highp float ta_mul58 = 6.283185307179586 * ntime;
    highp vec3 ta_vadd59 = ta_P + ((vec3(1.0, 0.0, 0.0) * cos(ta_mul58) + vec3(0.0, 0.0, 1.0) * sin(ta_mul58) - vec3(1.0, 0.0, 0.0)) * 0.15 + vec3(0.0, (-1.0), 0.0) * (1.2 * ntime));
    highp vec3 ta_vscale60 = ta_vadd59 * 2.0;
    highp vec3 ta_vscale61 = ta_vscale60 * 2.0;
    highp vec3 ta_vscale62 = ta_vscale60 * 4.0;
    highp float ta_add63 = abs(ta_snoise5(ta_vscale60.x, ta_vscale60.y, ta_vscale60.z, 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale61.x, ta_vscale61.y, ta_vscale61.z, 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale62.x, ta_vscale62.y, ta_vscale62.z, 2.0));
    highp vec3 ta_vadd64 = (ta_vadd59 + vec3(ta_add63, ta_add63, ta_add63) * 0.12) * 2.5 + vec3(0.1, 0.2, 0.37);
    highp vec3 ta_vscale65 = ta_vadd64 * 2.0;
    highp vec3 ta_vscale66 = ta_vadd64 * 4.0;
    highp float ta_add67 = abs(ta_snoise5(ta_vadd64.x, ta_vadd64.y, ta_vadd64.z, 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale65.x, ta_vscale65.y, ta_vscale65.z, 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale66.x, ta_vscale66.y, ta_vscale66.z, 2.0));
    highp vec3 ta_vscale68 = ta_vadd64 * 8.0;
    highp vec3 ta_vscale69 = ta_vadd64 * 16.0;
    highp float ta_mul70 = 0.9 * (ta_add67 + 0.125 * abs(ta_snoise5(ta_vscale68.x, ta_vscale68.y, ta_vscale68.z, 3.0)) + 0.0625 * abs(ta_snoise5(ta_vscale69.x, ta_vscale69.y, ta_vscale69.z, 4.0)));
    highp float ta_v6 = ta_mul70 < 0.15 ? 0.0 : (ta_mul70 >= 1.1 ? 1.0 : (ta_mul70 - 0.15) / (1.1 - 0.15) * ((ta_mul70 - 0.15) / (1.1 - 0.15)) * (3.0 - 2.0 * ((ta_mul70 - 0.15) / (1.1 - 0.15))));
    return ta_v6;
}

highp vec3 ta_color(highp vec3 ta_P, highp float ntime)
{
    highp float ta_mul72 = 6.283185307179586 * ntime;
    highp vec3 ta_vadd73 = ta_P + ((vec3(1.0, 0.0, 0.0) * cos(ta_mul72) + vec3(0.0, 0.0, 1.0) * sin(ta_mul72) - vec3(1.0, 0.0, 0.0)) * 0.15 + vec3(0.0, (-1.0), 0.0) * (1.2 * ntime));
    highp vec3 ta_vscale74 = ta_vadd73 * 2.0;
    highp vec3 ta_vscale75 = ta_vscale74 * 2.0;
    highp vec3 ta_vscale76 = ta_vscale74 * 4.0;
    highp float ta_add77 = abs(ta_snoise5(ta_vscale74.x, ta_vscale74.y, ta_vscale74.z, 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale75.x, ta_vscale75.y, ta_vscale75.z, 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale76.x, ta_vscale76.y, ta_vscale76.z, 2.0));
    highp vec3 ta_vadd78 = (ta_vadd73 + vec3(ta_add77, ta_add77, ta_add77) * 0.12) * 2.5 + vec3(0.1, 0.2, 0.37);
    highp vec3 ta_vscale79 = ta_vadd78 * 2.0;
    highp vec3 ta_vscale80 = ta_vadd78 * 4.0;
    highp float ta_add81 = abs(ta_snoise5(ta_vadd78.x, ta_vadd78.y, ta_vadd78.z, 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale79.x, ta_vscale79.y, ta_vscale79.z, 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale80.x, ta_vscale80.y, ta_vscale80.z, 2.0));
    highp vec3 ta_vscale82 = ta_vadd78 * 8.0;
    highp vec3 ta_vscale83 = ta_vadd78 * 16.0;
    highp float ta_mul84 = 0.9 * (ta_add81 + 0.125 * abs(ta_snoise5(ta_vscale82.x, ta_vscale82.y, ta_vscale82.z, 3.0)) + 0.0625 * abs(ta_snoise5(ta_vscale83.x, ta_vscale83.y, ta_vscale83.z, 4.0)));
    highp float ta_mul85 = 3.0 * min(max(ta_mul84 < 0.15 ? 0.0 : (ta_mul84 >= 1.1 ? 1.0 : (ta_mul84 - 0.15) / (1.1 - 0.15) * ((ta_mul84 - 0.15) / (1.1 - 0.15)) * (3.0 - 2.0 * ((ta_mul84 - 0.15) / (1.1 - 0.15)))), 0.0), 1.0);
    highp float ta_min86 = min(floor(ta_mul85), 2.0);
    highp vec3 ta_vsellt87 = ta_min86 < 1.0 ? vec3(0.02, 0.02, 0.03) : (ta_min86 < 2.0 ? vec3(0.02, 0.02, 0.03) : vec3(0.25, 0.25, 0.28));
    highp vec3 ta_vscale88 = ta_vsellt87 * (-0.5);
    highp vec3 ta_vsellt89 = ta_min86 < 1.0 ? vec3(0.02, 0.02, 0.03) : (ta_min86 < 2.0 ? vec3(0.25, 0.25, 0.28) : vec3(0.6, 0.6, 0.62));
    highp vec3 ta_vsellt90 = ta_min86 < 1.0 ? vec3(0.25, 0.25, 0.28) : (ta_min86 < 2.0 ? vec3(0.6, 0.6, 0.62) : vec3(0.92, 0.92, 0.95));
    highp vec3 ta_vsellt91 = ta_min86 < 1.0 ? vec3(0.6, 0.6, 0.62) : vec3(0.92, 0.92, 0.95);
    highp float ta_sub92 = ta_mul85 - ta_min86;
    highp vec3 ta_vscale93 = ((ta_vscale88 + ta_vsellt89 * 1.5 + ta_vsellt90 * (-1.5) + ta_vsellt91 * 0.5) * ta_sub92 + (ta_vsellt87 + ta_vsellt89 * (-2.5) + ta_vsellt90 * 2.0 + ta_vsellt91 * (-0.5))) * ta_sub92;
    highp vec3 ta_rgb7 = (ta_vscale93 + (ta_vscale88 + ta_vsellt90 * 0.5)) * ta_sub92 + ta_vsellt89;
    return ta_rgb7;
}

