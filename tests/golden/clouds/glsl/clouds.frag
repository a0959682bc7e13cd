#version 300 es
/* texanim fragment shader ta (exact mode: the reference noise): generated, do not edit.
 * Draws the scene's view at 64 x 64 pixels (gl_FragCoord) in linear RGB,
 * as texanim render does; set the uniform ntime (frame i of 4: ntime = i / N). */
precision highp float;
precision highp int;
#if defined(GL_ES) && !defined(GL_FRAGMENT_PRECISION_HIGH)
#error "texanim needs highp floats in fragment shaders"
#endif

uniform highp float ntime;
out highp vec4 ta_frag;

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float ta_perm0(highp float ta_v10)
{
    highp float ta_imod11 = ta_v10 - 289.0 * floor((ta_v10 + 0.5) / 289.0);
    highp float ta_mul12 = (34.0 * ta_imod11 + 10.0) * ta_imod11;
    return ta_mul12 - 289.0 * floor((ta_mul12 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float ta_fade1(highp float ta_t14)
{
    return ta_t14 * ta_t14 * ta_t14 * (ta_t14 * (ta_t14 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float ta_lerp2(highp float ta_t16, highp float ta_a17, highp float ta_b18)
{
    return ta_a17 + ta_t16 * (ta_b18 - ta_a17);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float ta_cell3(highp float ta_v20, highp float ta_sm21)
{
    highp float ta_add22 = floor(ta_v20) + ta_sm21;
    highp float ta_sub23 = ta_add22 - 289.0 * floor(ta_add22 * 0.0034602076124567475);
    highp float ta_sellt24 = ta_sub23 < 0.0 ? ta_sub23 + 289.0 : ta_sub23;
    return ta_sellt24 < 288.5 ? ta_sellt24 : ta_sellt24 - 289.0;
}

/* the w cell of v mod the period wp plus sw = seed mod wp */
highp float ta_cellw4(highp float ta_v26, highp float ta_sw27, highp float ta_wp28)
{
    highp float ta_add29 = floor(ta_v26) + ta_sw27;
    highp float ta_sub30 = ta_add29 - ta_wp28 * floor(ta_add29 * (1.0 / ta_wp28));
    highp float ta_sellt31 = ta_sub30 < 0.0 ? ta_sub30 + ta_wp28 : ta_sub30;
    return ta_sellt31 < ta_wp28 - 0.5 ? ta_sellt31 : ta_sellt31 - ta_wp28;
}

/* the 4-D gradient h mod 32 (zero on axis h mod 32 / 8, signs from bits 0, 1, 2) dotted with (x, y, z, w) */
highp float ta_gradw5(highp float ta_h33, highp float ta_x34, highp float ta_y35, highp float ta_z36, highp float ta_w37)
{
    highp float ta_imod38 = ta_h33 - 32.0 * floor((ta_h33 + 0.5) / 32.0);
    highp float ta_floor39 = floor(ta_imod38 * 0.125);
    highp float ta_sub40 = ta_imod38 - 8.0 * ta_floor39;
    highp float ta_sellt41 = ta_floor39 < 0.5 ? ta_y35 : ta_x34;
    highp float ta_floor42 = floor(ta_sub40 * 0.5);
    highp float ta_sellt43 = ta_floor39 < 1.5 ? ta_z36 : ta_y35;
    highp float ta_sellt44 = ta_floor39 < 2.5 ? ta_w37 : ta_z36;
    return (ta_sub40 - 2.0 * floor((ta_sub40 + 0.5) / 2.0) < 0.5 ? ta_sellt41 : -ta_sellt41) + (ta_floor42 - 2.0 * floor((ta_floor42 + 0.5) / 2.0) < 0.5 ? ta_sellt43 : -ta_sellt43) + (floor(ta_sub40 * 0.25) < 0.5 ? ta_sellt44 : -ta_sellt44);
}

/* signed 4-D reference noise 0.64 n in [-1,1], periodic in w with the integer period wp; sm the seed mod 289, sw the seed mod wp */
highp float ta_snoisew6(highp float ta_x46, highp float ta_y47, highp float ta_z48, highp float ta_w49, highp float ta_sm50, highp float ta_wp51, highp float ta_sw52)
{
    highp float ta_sub53 = ta_w49 - floor(ta_w49);
    highp float ta_sub54 = ta_z48 - floor(ta_z48);
    highp float ta_fade55 = ta_fade1(ta_sub54);
    highp float ta_sub56 = ta_y47 - floor(ta_y47);
    highp float ta_fade57 = ta_fade1(ta_sub56);
    highp float ta_sub58 = ta_x46 - floor(ta_x46);
    highp float ta_fade59 = ta_fade1(ta_sub58);
    highp float ta_cell60 = ta_cell3(ta_x46, ta_sm50);
    highp float ta_cell61 = ta_cell3(ta_y47, ta_sm50);
    highp float ta_add62 = ta_perm0(ta_cell60) + ta_cell61;
    highp float ta_cell63 = ta_cell3(ta_z48, ta_sm50);
    highp float ta_add64 = ta_perm0(ta_add62) + ta_cell63;
    highp float ta_perm65 = ta_perm0(ta_add64);
    highp float ta_cellw66 = ta_cellw4(ta_w49, ta_sw52, ta_wp51);
    highp float ta_add67 = ta_perm0(ta_cell60 + 1.0) + ta_cell61;
    highp float ta_add68 = ta_perm0(ta_add67) + ta_cell63;
    highp float ta_perm69 = ta_perm0(ta_add68);
    highp float ta_sub70 = ta_sub58 - 1.0;
    highp float ta_add71 = ta_perm0(ta_add62 + 1.0) + ta_cell63;
    highp float ta_perm72 = ta_perm0(ta_add71);
    highp float ta_sub73 = ta_sub56 - 1.0;
    highp float ta_add74 = ta_perm0(ta_add67 + 1.0) + ta_cell63;
    highp float ta_perm75 = ta_perm0(ta_add74);
    highp float ta_lerp76 = ta_lerp2(ta_fade57, ta_lerp2(ta_fade59, ta_gradw5(ta_perm0(ta_perm65 + ta_cellw66), ta_sub58, ta_sub56, ta_sub54, ta_sub53), ta_gradw5(ta_perm0(ta_perm69 + ta_cellw66), ta_sub70, ta_sub56, ta_sub54, ta_sub53)), ta_lerp2(ta_fade59, ta_gradw5(ta_perm0(ta_perm72 + ta_cellw66), ta_sub58, ta_sub73, ta_sub54, ta_sub53), ta_gradw5(ta_perm0(ta_perm75 + ta_cellw66), ta_sub70, ta_sub73, ta_sub54, ta_sub53)));
    highp float ta_perm77 = ta_perm0(ta_add64 + 1.0);
    highp float ta_sub78 = ta_sub54 - 1.0;
    highp float ta_perm79 = ta_perm0(ta_add68 + 1.0);
    highp float ta_perm80 = ta_perm0(ta_add71 + 1.0);
    highp float ta_perm81 = ta_perm0(ta_add74 + 1.0);
    highp float ta_lerp82 = ta_lerp2(ta_fade57, ta_lerp2(ta_fade59, ta_gradw5(ta_perm0(ta_perm77 + ta_cellw66), ta_sub58, ta_sub56, ta_sub78, ta_sub53), ta_gradw5(ta_perm0(ta_perm79 + ta_cellw66), ta_sub70, ta_sub56, ta_sub78, ta_sub53)), ta_lerp2(ta_fade59, ta_gradw5(ta_perm0(ta_perm80 + ta_cellw66), ta_sub58, ta_sub73, ta_sub78, ta_sub53), ta_gradw5(ta_perm0(ta_perm81 + ta_cellw66), ta_sub70, ta_sub73, ta_sub78, ta_sub53)));
    highp float ta_add83 = ta_cellw66 + 1.0;
    highp float ta_sellt84 = ta_add83 < ta_wp51 - 0.5 ? ta_add83 : 0.0;
    highp float ta_sub85 = ta_sub53 - 1.0;
    highp float ta_lerp86 = ta_lerp2(ta_fade57, ta_lerp2(ta_fade59, ta_gradw5(ta_perm0(ta_perm65 + ta_sellt84), ta_sub58, ta_sub56, ta_sub54, ta_sub85), ta_gradw5(ta_perm0(ta_perm69 + ta_sellt84), ta_sub70, ta_sub56, ta_sub54, ta_sub85)), ta_lerp2(ta_fade59, ta_gradw5(ta_perm0(ta_perm72 + ta_sellt84), ta_sub58, ta_sub73, ta_sub54, ta_sub85), ta_gradw5(ta_perm0(ta_perm75 + ta_sellt84), ta_sub70, ta_sub73, ta_sub54, ta_sub85)));
    highp float ta_lerp87 = ta_lerp2(ta_fade57, ta_lerp2(ta_fade59, ta_gradw5(ta_perm0(ta_perm77 + ta_sellt84), ta_sub58, ta_sub56, ta_sub78, ta_sub85), ta_gradw5(ta_perm0(ta_perm79 + ta_sellt84), ta_sub70, ta_sub56, ta_sub78, ta_sub85)), ta_lerp2(ta_fade59, ta_gradw5(ta_perm0(ta_perm80 + ta_sellt84), ta_sub58, ta_sub73, ta_sub78, ta_sub85), ta_gradw5(ta_perm0(ta_perm81 + ta_sellt84), ta_sub70, ta_sub73, ta_sub78, ta_sub85)));
    return 0.64 * ta_lerp2(ta_fade1(ta_sub53), ta_lerp2(ta_fade55, ta_lerp76, ta_lerp82), ta_lerp2(ta_fade55, ta_lerp86, ta_lerp87));
}

highp vec3 ta_color(highp vec3 ta_P, highp float ntime)
{
    highp vec3 ta_vadd89 = ta_P * 2.0 + vec3(0.3, 0.1, 0.37);
    highp float ta_mul90 = 3.0 * ntime;
    highp vec3 ta_vscale91 = ta_vadd89 * 2.0;
    highp vec3 ta_vscale92 = ta_vadd89 * 4.0;
    highp float ta_add93 = ta_snoisew6(ta_vadd89.x, ta_vadd89.y, ta_vadd89.z, ta_mul90, 0.0, 3.0, 0.0) + 0.5 * ta_snoisew6(ta_vscale91.x, ta_vscale91.y, ta_vscale91.z, ta_mul90 * 2.0, 1.0, 3.0, 1.0) + 0.25 * ta_snoisew6(ta_vscale92.x, ta_vscale92.y, ta_vscale92.z, ta_mul90 * 4.0, 2.0, 3.0, 2.0);
    highp vec3 ta_vscale94 = ta_vadd89 * 8.0;
    highp vec3 ta_vscale95 = ta_vadd89 * 16.0;
    highp vec3 ta_vscale96 = ta_vadd89 * 32.0;
    highp float ta_add97 = ta_add93 + 0.125 * ta_snoisew6(ta_vscale94.x, ta_vscale94.y, ta_vscale94.z, ta_mul90 * 8.0, 3.0, 3.0, 0.0) + 0.0625 * ta_snoisew6(ta_vscale95.x, ta_vscale95.y, ta_vscale95.z, ta_mul90 * 16.0, 4.0, 3.0, 1.0) + 0.03125 * ta_snoisew6(ta_vscale96.x, ta_vscale96.y, ta_vscale96.z, ta_mul90 * 32.0, 5.0, 3.0, 2.0);
    highp vec3 ta_vscale98 = ta_vadd89 * 64.0;
    highp float ta_add99 = 0.5 + 0.8 * (ta_add97 + 0.015625 * ta_snoisew6(ta_vscale98.x, ta_vscale98.y, ta_vscale98.z, ta_mul90 * 64.0, 6.0, 3.0, 0.0));
    highp float ta_mul100 = 3.0 * min(max(ta_add99 < 0.45 ? 0.0 : (ta_add99 >= 0.95 ? 1.0 : (ta_add99 - 0.45) / (0.95 - 0.45) * ((ta_add99 - 0.45) / (0.95 - 0.45)) * (3.0 - 2.0 * ((ta_add99 - 0.45) / (0.95 - 0.45)))), 0.0), 1.0);
    highp float ta_min101 = min(floor(ta_mul100), 2.0);
    highp vec3 ta_vsellt102 = ta_min101 < 1.0 ? vec3(0.2, 0.4, 0.85) : (ta_min101 < 2.0 ? vec3(0.5, 0.65, 0.9) : vec3(0.95, 0.95, 0.97));
    highp vec3 ta_rgb8 = (ta_vsellt102 * (-1.0) + (ta_min101 < 1.0 ? vec3(0.5, 0.65, 0.9) : (ta_min101 < 2.0 ? vec3(0.95, 0.95, 0.97) : vec3(1.0, 1.0, 1.0)))) * (ta_mul100 - ta_min101) + ta_vsellt102;
    return ta_rgb8;
}

void main()
{
    /* The reference camera: orthographic, down -z onto the plane z = 0;
     * the texture point is the pixel centre on the view window. */
    highp vec3 ta_w106 = vec3((-1.0) + gl_FragCoord.x * 0.03125, (-1.0) + gl_FragCoord.y * 0.03125, 0.0);
    highp vec3 ta_P104 = vec3(ta_w106.x, ta_w106.y, 0.0);
    highp vec3 ta_c105 = ta_color(ta_P104, ntime);
    highp vec3 ta_out9;
    ta_out9 = ta_c105;
    ta_frag = vec4(ta_out9, 1.0);
}
