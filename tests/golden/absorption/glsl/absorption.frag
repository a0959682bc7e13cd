#version 300 es
/* texanim fragment shader ta (exact mode: the reference noise): generated, do not edit.
 * Draws the scene's view at 64 x 64 pixels (gl_FragCoord) in linear RGB,
 * as texanim render does; set the uniform ntime (frame i of 4: ntime = i / (N - 1)). */
precision highp float;
precision highp int;
#if defined(GL_ES) && !defined(GL_FRAGMENT_PRECISION_HIGH)
#error "texanim needs highp floats in fragment shaders"
#endif

uniform highp float ntime;
out highp vec4 ta_frag;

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

highp vec3 ta_color(highp vec3 ta_P, highp float ntime)
{
    highp vec3 ta_vadd58 = ta_P * 3.0 + vec3(0.2, 0.4, 0.37);
    highp vec3 ta_vscale59 = ta_vadd58 * 2.0;
    highp vec3 ta_vscale60 = ta_vadd58 * 4.0;
    highp float ta_add61 = ta_snoise5(ta_vadd58.x, ta_vadd58.y, ta_vadd58.z, 0.0) + 0.5 * ta_snoise5(ta_vscale59.x, ta_vscale59.y, ta_vscale59.z, 1.0) + 0.25 * ta_snoise5(ta_vscale60.x, ta_vscale60.y, ta_vscale60.z, 2.0);
    highp vec3 ta_vscale62 = ta_vadd58 * 8.0;
    highp vec3 ta_vscale63 = ta_vadd58 * 16.0;
    highp vec3 ta_vscale64 = ta_vadd58 * 32.0;
    highp float ta_add65 = ta_add61 + 0.125 * ta_snoise5(ta_vscale62.x, ta_vscale62.y, ta_vscale62.z, 3.0) + 0.0625 * ta_snoise5(ta_vscale63.x, ta_vscale63.y, ta_vscale63.z, 4.0) + 0.03125 * ta_snoise5(ta_vscale64.x, ta_vscale64.y, ta_vscale64.z, 5.0);
    highp float ta_mul66 = 9.0 * min(max(0.5 + 0.7 * ta_add65, 0.0), 1.0);
    highp float ta_min67 = min(floor(ta_mul66), 8.0);
    highp float ta_clamp68 = min(max(ntime, 0.0), 1.0);
    highp float ta_pow69 = pow(ta_clamp68, 4.0);
    highp vec3 ta_vmix70 = vec3(0.1, 0.0, 0.3) * (1.0 - ta_pow69) + vec3(0.02, 0.02, 0.05) * ta_pow69;
    highp float ta_pow71 = pow(ta_clamp68, 3.5);
    highp vec3 ta_vmix72 = vec3(0.2, 0.1, 0.6) * (1.0 - ta_pow71) + vec3(0.03, 0.03, 0.06) * ta_pow71;
    highp float ta_pow73 = pow(ta_clamp68, 3.0);
    highp vec3 ta_vmix74 = vec3(0.1, 0.3, 0.8) * (1.0 - ta_pow73) + vec3(0.04, 0.04, 0.07) * ta_pow73;
    highp float ta_pow75 = pow(ta_clamp68, 2.5);
    highp vec3 ta_vmix76 = vec3(0.0, 0.6, 0.7) * (1.0 - ta_pow75) + vec3(0.05, 0.05, 0.08) * ta_pow75;
    highp float ta_pow77 = pow(ta_clamp68, 2.0);
    highp vec3 ta_vmix78 = vec3(0.1, 0.7, 0.3) * (1.0 - ta_pow77) + vec3(0.06, 0.06, 0.09) * ta_pow77;
    highp float ta_pow79 = pow(ta_clamp68, 1.6);
    highp vec3 ta_vmix80 = vec3(0.6, 0.8, 0.1) * (1.0 - ta_pow79) + vec3(0.07, 0.07, 0.1) * ta_pow79;
    highp float ta_pow81 = pow(ta_clamp68, 1.3);
    highp vec3 ta_vmix82 = vec3(0.9, 0.8, 0.1) * (1.0 - ta_pow81) + vec3(0.08, 0.08, 0.11) * ta_pow81;
    highp vec3 ta_vmix83 = vec3(1.0, 0.5, 0.0) * (1.0 - ta_clamp68) + vec3(0.09, 0.09, 0.12) * ta_clamp68;
    highp vec3 ta_vsellt84 = ta_min67 < 4.0 ? (ta_min67 < 2.0 ? ta_vmix70 : (ta_min67 < 3.0 ? ta_vmix72 : ta_vmix74)) : (ta_min67 < 6.0 ? (ta_min67 < 5.0 ? ta_vmix76 : ta_vmix78) : (ta_min67 < 7.0 ? ta_vmix80 : (ta_min67 < 8.0 ? ta_vmix82 : ta_vmix83)));
    highp vec3 ta_vscale85 = ta_vsellt84 * (-0.5);
    highp float ta_pow86 = pow(ta_clamp68, 0.7);
    highp vec3 ta_vmix87 = vec3(0.9, 0.2, 0.1) * (1.0 - ta_pow86) + vec3(0.1, 0.1, 0.13) * ta_pow86;
    highp vec3 ta_vsellt88 = ta_min67 < 4.0 ? (ta_min67 < 2.0 ? (ta_min67 < 1.0 ? ta_vmix70 : ta_vmix72) : (ta_min67 < 3.0 ? ta_vmix74 : ta_vmix76)) : (ta_min67 < 6.0 ? (ta_min67 < 5.0 ? ta_vmix78 : ta_vmix80) : (ta_min67 < 7.0 ? ta_vmix82 : (ta_min67 < 8.0 ? ta_vmix83 : ta_vmix87)));
    highp float ta_pow89 = pow(ta_clamp68, 0.5);
    highp vec3 ta_vmix90 = vec3(0.7, 0.0, 0.2) * (1.0 - ta_pow89) + vec3(0.11, 0.11, 0.14) * ta_pow89;
    highp vec3 ta_vsellt91 = ta_min67 < 4.0 ? (ta_min67 < 2.0 ? (ta_min67 < 1.0 ? ta_vmix72 : ta_vmix74) : (ta_min67 < 3.0 ? ta_vmix76 : ta_vmix78)) : (ta_min67 < 6.0 ? (ta_min67 < 5.0 ? ta_vmix80 : ta_vmix82) : (ta_min67 < 7.0 ? ta_vmix83 : (ta_min67 < 8.0 ? ta_vmix87 : ta_vmix90)));
    highp vec3 ta_vsellt92 = ta_min67 < 4.0 ? (ta_min67 < 2.0 ? (ta_min67 < 1.0 ? ta_vmix74 : ta_vmix76) : (ta_min67 < 3.0 ? ta_vmix78 : ta_vmix80)) : (ta_min67 < 6.0 ? (ta_min67 < 5.0 ? ta_vmix82 : ta_vmix83) : (ta_min67 < 7.0 ? ta_vmix87 : ta_vmix90));
    highp float ta_sub93 = ta_mul66 - ta_min67;
    highp vec3 ta_vscale94 = ((ta_vscale85 + ta_vsellt88 * 1.5 + ta_vsellt91 * (-1.5) + ta_vsellt92 * 0.5) * ta_sub93 + (ta_vsellt84 + ta_vsellt88 * (-2.5) + ta_vsellt91 * 2.0 + ta_vsellt92 * (-0.5))) * ta_sub93;
    highp vec3 ta_rgb7 = (ta_vscale94 + (ta_vscale85 + ta_vsellt91 * 0.5)) * ta_sub93 + ta_vsellt88;
    return ta_rgb7;
}

void main()
{
    /* The reference camera: orthographic, down -z onto the plane z = 0;
     * the texture point is the pixel centre on the view window. */
    highp vec3 ta_w98 = vec3((-1.0) + gl_FragCoord.x * 0.03125, (-1.0) + gl_FragCoord.y * 0.03125, 0.0);
    highp vec3 ta_P96 = vec3(ta_w98.x, ta_w98.y, 0.0);
    highp vec3 ta_c97 = ta_color(ta_P96, ntime);
    highp vec3 ta_out8;
    ta_out8 = ta_c97;
    ta_frag = vec4(ta_out8, 1.0);
}
