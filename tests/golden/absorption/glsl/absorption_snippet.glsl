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
    highp vec3 ta_vadd58 = ta_P * 3.0 + vec3(0.2, 0.4, 0.37);
    highp vec3 ta_vscale59 = ta_vadd58 * 2.0;
    highp vec3 ta_vscale60 = ta_vadd58 * 4.0;
    highp float ta_add61 = ta_snoise5(ta_vadd58.x, ta_vadd58.y, ta_vadd58.z, 0.0) + 0.5 * ta_snoise5(ta_vscale59.x, ta_vscale59.y, ta_vscale59.z, 1.0) + 0.25 * ta_snoise5(ta_vscale60.x, ta_vscale60.y, ta_vscale60.z, 2.0);
    highp vec3 ta_vscale62 = ta_vadd58 * 8.0;
    highp vec3 ta_vscale63 = ta_vadd58 * 16.0;
    highp vec3 ta_vscale64 = ta_vadd58 * 32.0;
    highp float ta_add65 = ta_add61 + 0.125 * ta_snoise5(ta_vscale62.x, ta_vscale62.y, ta_vscale62.z, 3.0) + 0.0625 * ta_snoise5(ta_vscale63.x, ta_vscale63.y, ta_vscale63.z, 4.0) + 0.03125 * ta_snoise5(ta_vscale64.x, ta_vscale64.y, ta_vscale64.z, 5.0);
    highp float ta_v6 = 0.5 + 0.7 * ta_add65;
    return ta_v6;
}

highp vec3 ta_color(highp vec3 ta_P, highp float ntime)
{
    highp vec3 ta_vadd67 = ta_P * 3.0 + vec3(0.2, 0.4, 0.37);
    highp vec3 ta_vscale68 = ta_vadd67 * 2.0;
    highp vec3 ta_vscale69 = ta_vadd67 * 4.0;
    highp float ta_add70 = ta_snoise5(ta_vadd67.x, ta_vadd67.y, ta_vadd67.z, 0.0) + 0.5 * ta_snoise5(ta_vscale68.x, ta_vscale68.y, ta_vscale68.z, 1.0) + 0.25 * ta_snoise5(ta_vscale69.x, ta_vscale69.y, ta_vscale69.z, 2.0);
    highp vec3 ta_vscale71 = ta_vadd67 * 8.0;
    highp vec3 ta_vscale72 = ta_vadd67 * 16.0;
    highp vec3 ta_vscale73 = ta_vadd67 * 32.0;
    highp float ta_add74 = ta_add70 + 0.125 * ta_snoise5(ta_vscale71.x, ta_vscale71.y, ta_vscale71.z, 3.0) + 0.0625 * ta_snoise5(ta_vscale72.x, ta_vscale72.y, ta_vscale72.z, 4.0) + 0.03125 * ta_snoise5(ta_vscale73.x, ta_vscale73.y, ta_vscale73.z, 5.0);
    highp float ta_mul75 = 9.0 * min(max(0.5 + 0.7 * ta_add74, 0.0), 1.0);
    highp float ta_min76 = min(floor(ta_mul75), 8.0);
    highp float ta_clamp77 = min(max(ntime, 0.0), 1.0);
    highp float ta_pow78 = pow(ta_clamp77, 4.0);
    highp vec3 ta_vmix79 = vec3(0.1, 0.0, 0.3) * (1.0 - ta_pow78) + vec3(0.02, 0.02, 0.05) * ta_pow78;
    highp float ta_pow80 = pow(ta_clamp77, 3.5);
    highp vec3 ta_vmix81 = vec3(0.2, 0.1, 0.6) * (1.0 - ta_pow80) + vec3(0.03, 0.03, 0.06) * ta_pow80;
    highp float ta_pow82 = pow(ta_clamp77, 3.0);
    highp vec3 ta_vmix83 = vec3(0.1, 0.3, 0.8) * (1.0 - ta_pow82) + vec3(0.04, 0.04, 0.07) * ta_pow82;
    highp float ta_pow84 = pow(ta_clamp77, 2.5);
    highp vec3 ta_vmix85 = vec3(0.0, 0.6, 0.7) * (1.0 - ta_pow84) + vec3(0.05, 0.05, 0.08) * ta_pow84;
    highp float ta_pow86 = pow(ta_clamp77, 2.0);
    highp vec3 ta_vmix87 = vec3(0.1, 0.7, 0.3) * (1.0 - ta_pow86) + vec3(0.06, 0.06, 0.09) * ta_pow86;
    highp float ta_pow88 = pow(ta_clamp77, 1.6);
    highp vec3 ta_vmix89 = vec3(0.6, 0.8, 0.1) * (1.0 - ta_pow88) + vec3(0.07, 0.07, 0.1) * ta_pow88;
    highp float ta_pow90 = pow(ta_clamp77, 1.3);
    highp vec3 ta_vmix91 = vec3(0.9, 0.8, 0.1) * (1.0 - ta_pow90) + vec3(0.08, 0.08, 0.11) * ta_pow90;
    highp vec3 ta_vmix92 = vec3(1.0, 0.5, 0.0) * (1.0 - ta_clamp77) + vec3(0.09, 0.09, 0.12) * ta_clamp77;
    highp vec3 ta_vsellt93 = ta_min76 < 4.0 ? (ta_min76 < 2.0 ? ta_vmix79 : (ta_min76 < 3.0 ? ta_vmix81 : ta_vmix83)) : (ta_min76 < 6.0 ? (ta_min76 < 5.0 ? ta_vmix85 : ta_vmix87) : (ta_min76 < 7.0 ? ta_vmix89 : (ta_min76 < 8.0 ? ta_vmix91 : ta_vmix92)));
    highp vec3 ta_vscale94 = ta_vsellt93 * (-0.5);
    highp float ta_pow95 = pow(ta_clamp77, 0.7);
    highp vec3 ta_vmix96 = vec3(0.9, 0.2, 0.1) * (1.0 - ta_pow95) + vec3(0.1, 0.1, 0.13) * ta_pow95;
    highp vec3 ta_vsellt97 = ta_min76 < 4.0 ? (ta_min76 < 2.0 ? (ta_min76 < 1.0 ? ta_vmix79 : ta_vmix81) : (ta_min76 < 3.0 ? ta_vmix83 : ta_vmix85)) : (ta_min76 < 6.0 ? (ta_min76 < 5.0 ? ta_vmix87 : ta_vmix89) : (ta_min76 < 7.0 ? ta_vmix91 : (ta_min76 < 8.0 ? ta_vmix92 : ta_vmix96)));
    highp float ta_pow98 = pow(ta_clamp77, 0.5);
    highp vec3 ta_vmix99 = vec3(0.7, 0.0, 0.2) * (1.0 - ta_pow98) + vec3(0.11, 0.11, 0.14) * ta_pow98;
    highp vec3 ta_vsellt100 = ta_min76 < 4.0 ? (ta_min76 < 2.0 ? (ta_min76 < 1.0 ? ta_vmix81 : ta_vmix83) : (ta_min76 < 3.0 ? ta_vmix85 : ta_vmix87)) : (ta_min76 < 6.0 ? (ta_min76 < 5.0 ? ta_vmix89 : ta_vmix91) : (ta_min76 < 7.0 ? ta_vmix92 : (ta_min76 < 8.0 ? ta_vmix96 : ta_vmix99)));
    highp vec3 ta_vsellt101 = ta_min76 < 4.0 ? (ta_min76 < 2.0 ? (ta_min76 < 1.0 ? ta_vmix83 : ta_vmix85) : (ta_min76 < 3.0 ? ta_vmix87 : ta_vmix89)) : (ta_min76 < 6.0 ? (ta_min76 < 5.0 ? ta_vmix91 : ta_vmix92) : (ta_min76 < 7.0 ? ta_vmix96 : ta_vmix99));
    highp float ta_sub102 = ta_mul75 - ta_min76;
    highp vec3 ta_vscale103 = ((ta_vscale94 + ta_vsellt97 * 1.5 + ta_vsellt100 * (-1.5) + ta_vsellt101 * 0.5) * ta_sub102 + (ta_vsellt93 + ta_vsellt97 * (-2.5) + ta_vsellt100 * 2.0 + ta_vsellt101 * (-0.5))) * ta_sub102;
    highp vec3 ta_rgb7 = (ta_vscale103 + (ta_vscale94 + ta_vsellt100 * 0.5)) * ta_sub102 + ta_vsellt97;
    return ta_rgb7;
}

