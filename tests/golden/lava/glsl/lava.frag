#version 300 es
/* texanim fragment shader lava (exact mode: the reference noise): generated, do not edit.
 * Draws the scene's view at 64 x 64 pixels (gl_FragCoord) in linear RGB,
 * as texanim render does; set the uniform ntime (frame i of 4: ntime = i / (N - 1)). */
precision highp float;
precision highp int;
#if defined(GL_ES) && !defined(GL_FRAGMENT_PRECISION_HIGH)
#error "texanim needs highp floats in fragment shaders"
#endif

uniform highp float ntime;
out highp vec4 lava_frag;

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float lava_perm0(highp float lava_v10)
{
    highp float lava_imod11 = lava_v10 - 289.0 * floor((lava_v10 + 0.5) / 289.0);
    highp float lava_mul12 = (34.0 * lava_imod11 + 10.0) * lava_imod11;
    return lava_mul12 - 289.0 * floor((lava_mul12 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float lava_fade1(highp float lava_t14)
{
    return lava_t14 * lava_t14 * lava_t14 * (lava_t14 * (lava_t14 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float lava_lerp2(highp float lava_t16, highp float lava_a17, highp float lava_b18)
{
    return lava_a17 + lava_t16 * (lava_b18 - lava_a17);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float lava_cell3(highp float lava_v20, highp float lava_sm21)
{
    highp float lava_add22 = floor(lava_v20) + lava_sm21;
    highp float lava_sub23 = lava_add22 - 289.0 * floor(lava_add22 * 0.0034602076124567475);
    highp float lava_sellt24 = lava_sub23 < 0.0 ? lava_sub23 + 289.0 : lava_sub23;
    return lava_sellt24 < 288.5 ? lava_sellt24 : lava_sellt24 - 289.0;
}

/* the w cell of v mod the period wp plus sw = seed mod wp */
highp float lava_cellw4(highp float lava_v26, highp float lava_sw27, highp float lava_wp28)
{
    highp float lava_add29 = floor(lava_v26) + lava_sw27;
    highp float lava_sub30 = lava_add29 - lava_wp28 * floor(lava_add29 * (1.0 / lava_wp28));
    highp float lava_sellt31 = lava_sub30 < 0.0 ? lava_sub30 + lava_wp28 : lava_sub30;
    return lava_sellt31 < lava_wp28 - 0.5 ? lava_sellt31 : lava_sellt31 - lava_wp28;
}

/* the 4-D gradient h mod 32 (zero on axis h mod 32 / 8, signs from bits 0, 1, 2) dotted with (x, y, z, w) */
highp float lava_gradw5(highp float lava_h33, highp float lava_x34, highp float lava_y35, highp float lava_z36, highp float lava_w37)
{
    highp float lava_imod38 = lava_h33 - 32.0 * floor((lava_h33 + 0.5) / 32.0);
    highp float lava_floor39 = floor(lava_imod38 * 0.125);
    highp float lava_sub40 = lava_imod38 - 8.0 * lava_floor39;
    highp float lava_sellt41 = lava_floor39 < 0.5 ? lava_y35 : lava_x34;
    highp float lava_floor42 = floor(lava_sub40 * 0.5);
    highp float lava_sellt43 = lava_floor39 < 1.5 ? lava_z36 : lava_y35;
    highp float lava_sellt44 = lava_floor39 < 2.5 ? lava_w37 : lava_z36;
    return (lava_sub40 - 2.0 * floor((lava_sub40 + 0.5) / 2.0) < 0.5 ? lava_sellt41 : -lava_sellt41) + (lava_floor42 - 2.0 * floor((lava_floor42 + 0.5) / 2.0) < 0.5 ? lava_sellt43 : -lava_sellt43) + (floor(lava_sub40 * 0.25) < 0.5 ? lava_sellt44 : -lava_sellt44);
}

/* signed 4-D reference noise 0.64 n in [-1,1], periodic in w with the integer period wp; sm the seed mod 289, sw the seed mod wp */
highp float lava_snoisew6(highp float lava_x46, highp float lava_y47, highp float lava_z48, highp float lava_w49, highp float lava_sm50, highp float lava_wp51, highp float lava_sw52)
{
    highp float lava_sub53 = lava_w49 - floor(lava_w49);
    highp float lava_sub54 = lava_z48 - floor(lava_z48);
    highp float lava_fade55 = lava_fade1(lava_sub54);
    highp float lava_sub56 = lava_y47 - floor(lava_y47);
    highp float lava_fade57 = lava_fade1(lava_sub56);
    highp float lava_sub58 = lava_x46 - floor(lava_x46);
    highp float lava_fade59 = lava_fade1(lava_sub58);
    highp float lava_cell60 = lava_cell3(lava_x46, lava_sm50);
    highp float lava_cell61 = lava_cell3(lava_y47, lava_sm50);
    highp float lava_add62 = lava_perm0(lava_cell60) + lava_cell61;
    highp float lava_cell63 = lava_cell3(lava_z48, lava_sm50);
    highp float lava_add64 = lava_perm0(lava_add62) + lava_cell63;
    highp float lava_perm65 = lava_perm0(lava_add64);
    highp float lava_cellw66 = lava_cellw4(lava_w49, lava_sw52, lava_wp51);
    highp float lava_add67 = lava_perm0(lava_cell60 + 1.0) + lava_cell61;
    highp float lava_add68 = lava_perm0(lava_add67) + lava_cell63;
    highp float lava_perm69 = lava_perm0(lava_add68);
    highp float lava_sub70 = lava_sub58 - 1.0;
    highp float lava_add71 = lava_perm0(lava_add62 + 1.0) + lava_cell63;
    highp float lava_perm72 = lava_perm0(lava_add71);
    highp float lava_sub73 = lava_sub56 - 1.0;
    highp float lava_add74 = lava_perm0(lava_add67 + 1.0) + lava_cell63;
    highp float lava_perm75 = lava_perm0(lava_add74);
    highp float lava_lerp76 = lava_lerp2(lava_fade57, lava_lerp2(lava_fade59, lava_gradw5(lava_perm0(lava_perm65 + lava_cellw66), lava_sub58, lava_sub56, lava_sub54, lava_sub53), lava_gradw5(lava_perm0(lava_perm69 + lava_cellw66), lava_sub70, lava_sub56, lava_sub54, lava_sub53)), lava_lerp2(lava_fade59, lava_gradw5(lava_perm0(lava_perm72 + lava_cellw66), lava_sub58, lava_sub73, lava_sub54, lava_sub53), lava_gradw5(lava_perm0(lava_perm75 + lava_cellw66), lava_sub70, lava_sub73, lava_sub54, lava_sub53)));
    highp float lava_perm77 = lava_perm0(lava_add64 + 1.0);
    highp float lava_sub78 = lava_sub54 - 1.0;
    highp float lava_perm79 = lava_perm0(lava_add68 + 1.0);
    highp float lava_perm80 = lava_perm0(lava_add71 + 1.0);
    highp float lava_perm81 = lava_perm0(lava_add74 + 1.0);
    highp float lava_lerp82 = lava_lerp2(lava_fade57, lava_lerp2(lava_fade59, lava_gradw5(lava_perm0(lava_perm77 + lava_cellw66), lava_sub58, lava_sub56, lava_sub78, lava_sub53), lava_gradw5(lava_perm0(lava_perm79 + lava_cellw66), lava_sub70, lava_sub56, lava_sub78, lava_sub53)), lava_lerp2(lava_fade59, lava_gradw5(lava_perm0(lava_perm80 + lava_cellw66), lava_sub58, lava_sub73, lava_sub78, lava_sub53), lava_gradw5(lava_perm0(lava_perm81 + lava_cellw66), lava_sub70, lava_sub73, lava_sub78, lava_sub53)));
    highp float lava_add83 = lava_cellw66 + 1.0;
    highp float lava_sellt84 = lava_add83 < lava_wp51 - 0.5 ? lava_add83 : 0.0;
    highp float lava_sub85 = lava_sub53 - 1.0;
    highp float lava_lerp86 = lava_lerp2(lava_fade57, lava_lerp2(lava_fade59, lava_gradw5(lava_perm0(lava_perm65 + lava_sellt84), lava_sub58, lava_sub56, lava_sub54, lava_sub85), lava_gradw5(lava_perm0(lava_perm69 + lava_sellt84), lava_sub70, lava_sub56, lava_sub54, lava_sub85)), lava_lerp2(lava_fade59, lava_gradw5(lava_perm0(lava_perm72 + lava_sellt84), lava_sub58, lava_sub73, lava_sub54, lava_sub85), lava_gradw5(lava_perm0(lava_perm75 + lava_sellt84), lava_sub70, lava_sub73, lava_sub54, lava_sub85)));
    highp float lava_lerp87 = lava_lerp2(lava_fade57, lava_lerp2(lava_fade59, lava_gradw5(lava_perm0(lava_perm77 + lava_sellt84), lava_sub58, lava_sub56, lava_sub78, lava_sub85), lava_gradw5(lava_perm0(lava_perm79 + lava_sellt84), lava_sub70, lava_sub56, lava_sub78, lava_sub85)), lava_lerp2(lava_fade59, lava_gradw5(lava_perm0(lava_perm80 + lava_sellt84), lava_sub58, lava_sub73, lava_sub78, lava_sub85), lava_gradw5(lava_perm0(lava_perm81 + lava_sellt84), lava_sub70, lava_sub73, lava_sub78, lava_sub85)));
    return 0.64 * lava_lerp2(lava_fade1(lava_sub53), lava_lerp2(lava_fade55, lava_lerp76, lava_lerp82), lava_lerp2(lava_fade55, lava_lerp86, lava_lerp87));
}

highp vec3 lava_color(highp vec3 lava_P, highp float ntime)
{
    highp vec3 lava_vadd89 = lava_P + vec3(1.0, 0.2, 0.0) * (0.4 * ntime);
    highp vec3 lava_vscale90 = lava_vadd89 * 1.2;
    highp float lava_vx91 = lava_vscale90.x;
    highp float lava_vy92 = lava_vscale90.y;
    highp float lava_vz93 = lava_vscale90.z;
    highp vec3 lava_vec94 = vec3(2.0 * (0.5 + 0.5 * lava_snoisew6(lava_vx91, lava_vy92, lava_vz93, ntime, 0.0, 289.0, 0.0)) - 1.0, 2.0 * (0.5 + 0.5 * lava_snoisew6(lava_vx91, lava_vy92, lava_vz93, ntime, 101.0, 289.0, 101.0)) - 1.0, 2.0 * (0.5 + 0.5 * lava_snoisew6(lava_vx91, lava_vy92, lava_vz93, ntime, 203.0, 289.0, 203.0)) - 1.0);
    highp vec3 lava_vadd95 = (lava_vadd89 + lava_vec94 * 0.15) * 2.0 + vec3(0.0, 0.0, 0.37);
    highp float lava_mul96 = 1.5 * ntime;
    highp vec3 lava_vscale97 = lava_vadd95 * 2.0;
    highp vec3 lava_vscale98 = lava_vadd95 * 4.0;
    highp float lava_add99 = abs(lava_snoisew6(lava_vadd95.x, lava_vadd95.y, lava_vadd95.z, lava_mul96, 0.0, 289.0, 0.0)) + 0.5 * abs(lava_snoisew6(lava_vscale97.x, lava_vscale97.y, lava_vscale97.z, lava_mul96 * 2.0, 1.0, 289.0, 1.0)) + 0.25 * abs(lava_snoisew6(lava_vscale98.x, lava_vscale98.y, lava_vscale98.z, lava_mul96 * 4.0, 2.0, 289.0, 2.0));
    highp vec3 lava_vscale100 = lava_vadd95 * 8.0;
    highp vec3 lava_vscale101 = lava_vadd95 * 16.0;
    highp float lava_add102 = lava_add99 + 0.125 * abs(lava_snoisew6(lava_vscale100.x, lava_vscale100.y, lava_vscale100.z, lava_mul96 * 8.0, 3.0, 289.0, 3.0)) + 0.0625 * abs(lava_snoisew6(lava_vscale101.x, lava_vscale101.y, lava_vscale101.z, lava_mul96 * 16.0, 4.0, 289.0, 4.0));
    highp float lava_mul103 = 4.0 * min(max(2.2 * lava_add102, 0.0), 1.0);
    highp float lava_min104 = min(floor(lava_mul103), 3.0);
    highp vec3 lava_vsellt105 = lava_min104 < 2.0 ? vec3(1.0, 0.95, 0.5) : (lava_min104 < 3.0 ? vec3(1.0, 0.55, 0.05) : vec3(0.75, 0.12, 0.0));
    highp vec3 lava_vscale106 = lava_vsellt105 * (-0.5);
    highp vec3 lava_vsellt107 = lava_min104 < 2.0 ? (lava_min104 < 1.0 ? vec3(1.0, 0.95, 0.5) : vec3(1.0, 0.55, 0.05)) : (lava_min104 < 3.0 ? vec3(0.75, 0.12, 0.0) : vec3(0.25, 0.02, 0.0));
    highp vec3 lava_vsellt108 = lava_min104 < 2.0 ? (lava_min104 < 1.0 ? vec3(1.0, 0.55, 0.05) : vec3(0.75, 0.12, 0.0)) : (lava_min104 < 3.0 ? vec3(0.25, 0.02, 0.0) : vec3(0.05, 0.02, 0.02));
    highp vec3 lava_vsellt109 = lava_min104 < 2.0 ? (lava_min104 < 1.0 ? vec3(0.75, 0.12, 0.0) : vec3(0.25, 0.02, 0.0)) : vec3(0.05, 0.02, 0.02);
    highp float lava_sub110 = lava_mul103 - lava_min104;
    highp vec3 lava_vscale111 = ((lava_vscale106 + lava_vsellt107 * 1.5 + lava_vsellt108 * (-1.5) + lava_vsellt109 * 0.5) * lava_sub110 + (lava_vsellt105 + lava_vsellt107 * (-2.5) + lava_vsellt108 * 2.0 + lava_vsellt109 * (-0.5))) * lava_sub110;
    highp vec3 lava_rgb8 = (lava_vscale111 + (lava_vscale106 + lava_vsellt108 * 0.5)) * lava_sub110 + lava_vsellt107;
    return lava_rgb8;
}

void main()
{
    /* The reference camera: orthographic, down -z onto the plane z = 0;
     * the texture point is the pixel centre on the view window. */
    highp vec3 lava_w115 = vec3((-1.0) + gl_FragCoord.x * 0.03125, (-1.0) + gl_FragCoord.y * 0.03125, 0.0);
    highp vec3 lava_P113 = vec3(lava_w115.x, lava_w115.y, 0.0);
    highp vec3 lava_c114 = lava_color(lava_P113, ntime);
    highp vec3 lava_out9;
    lava_out9 = lava_c114;
    lava_frag = vec4(lava_out9, 1.0);
}
