/* texanim GLSL snippet clouds (exact mode: the reference noise): generated, do not edit.
 * GLSL ES 3.00 or GLSL 3.30: paste at file scope, then call
 *   highp float clouds_value(highp vec3 P, highp float ntime)  the texture value
 *   highp vec3  clouds_color(highp vec3 P, highp float ntime)  its linear RGB colour
 * with ntime the normalised time in [0,1]. Every name starts with clouds_; the
 * exposed parameters are uniforms the host sets. Needs highp floats. */

#if defined(GL_ES) && !defined(GL_FRAGMENT_PRECISION_HIGH)
#error "texanim needs highp floats in fragment shaders"
#endif

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float clouds_perm0(highp float clouds_v10)
{
    highp float clouds_imod11 = clouds_v10 - 289.0 * floor((clouds_v10 + 0.5) / 289.0);
    highp float clouds_mul12 = (34.0 * clouds_imod11 + 10.0) * clouds_imod11;
    return clouds_mul12 - 289.0 * floor((clouds_mul12 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float clouds_fade1(highp float clouds_t14)
{
    return clouds_t14 * clouds_t14 * clouds_t14 * (clouds_t14 * (clouds_t14 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float clouds_lerp2(highp float clouds_t16, highp float clouds_a17, highp float clouds_b18)
{
    return clouds_a17 + clouds_t16 * (clouds_b18 - clouds_a17);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float clouds_cell3(highp float clouds_v20, highp float clouds_sm21)
{
    highp float clouds_add22 = floor(clouds_v20) + clouds_sm21;
    highp float clouds_sub23 = clouds_add22 - 289.0 * floor(clouds_add22 * 0.0034602076124567475);
    highp float clouds_sellt24 = clouds_sub23 < 0.0 ? clouds_sub23 + 289.0 : clouds_sub23;
    return clouds_sellt24 < 288.5 ? clouds_sellt24 : clouds_sellt24 - 289.0;
}

/* the w cell of v mod the period wp plus sw = seed mod wp */
highp float clouds_cellw4(highp float clouds_v26, highp float clouds_sw27, highp float clouds_wp28)
{
    highp float clouds_add29 = floor(clouds_v26) + clouds_sw27;
    highp float clouds_sub30 = clouds_add29 - clouds_wp28 * floor(clouds_add29 * (1.0 / clouds_wp28));
    highp float clouds_sellt31 = clouds_sub30 < 0.0 ? clouds_sub30 + clouds_wp28 : clouds_sub30;
    return clouds_sellt31 < clouds_wp28 - 0.5 ? clouds_sellt31 : clouds_sellt31 - clouds_wp28;
}

/* the 4-D gradient h mod 32 (zero on axis h mod 32 / 8, signs from bits 0, 1, 2) dotted with (x, y, z, w) */
highp float clouds_gradw5(highp float clouds_h33, highp float clouds_x34, highp float clouds_y35, highp float clouds_z36, highp float clouds_w37)
{
    highp float clouds_imod38 = clouds_h33 - 32.0 * floor((clouds_h33 + 0.5) / 32.0);
    highp float clouds_floor39 = floor(clouds_imod38 * 0.125);
    highp float clouds_sub40 = clouds_imod38 - 8.0 * clouds_floor39;
    highp float clouds_sellt41 = clouds_floor39 < 0.5 ? clouds_y35 : clouds_x34;
    highp float clouds_floor42 = floor(clouds_sub40 * 0.5);
    highp float clouds_sellt43 = clouds_floor39 < 1.5 ? clouds_z36 : clouds_y35;
    highp float clouds_sellt44 = clouds_floor39 < 2.5 ? clouds_w37 : clouds_z36;
    return (clouds_sub40 - 2.0 * floor((clouds_sub40 + 0.5) / 2.0) < 0.5 ? clouds_sellt41 : -clouds_sellt41) + (clouds_floor42 - 2.0 * floor((clouds_floor42 + 0.5) / 2.0) < 0.5 ? clouds_sellt43 : -clouds_sellt43) + (floor(clouds_sub40 * 0.25) < 0.5 ? clouds_sellt44 : -clouds_sellt44);
}

/* signed 4-D reference noise 0.64 n in [-1,1], periodic in w with the integer period wp; sm the seed mod 289, sw the seed mod wp */
highp float clouds_snoisew6(highp float clouds_x46, highp float clouds_y47, highp float clouds_z48, highp float clouds_w49, highp float clouds_sm50, highp float clouds_wp51, highp float clouds_sw52)
{
    highp float clouds_sub53 = clouds_w49 - floor(clouds_w49);
    highp float clouds_sub54 = clouds_z48 - floor(clouds_z48);
    highp float clouds_fade55 = clouds_fade1(clouds_sub54);
    highp float clouds_sub56 = clouds_y47 - floor(clouds_y47);
    highp float clouds_fade57 = clouds_fade1(clouds_sub56);
    highp float clouds_sub58 = clouds_x46 - floor(clouds_x46);
    highp float clouds_fade59 = clouds_fade1(clouds_sub58);
    highp float clouds_cell60 = clouds_cell3(clouds_x46, clouds_sm50);
    highp float clouds_cell61 = clouds_cell3(clouds_y47, clouds_sm50);
    highp float clouds_add62 = clouds_perm0(clouds_cell60) + clouds_cell61;
    highp float clouds_cell63 = clouds_cell3(clouds_z48, clouds_sm50);
    highp float clouds_add64 = clouds_perm0(clouds_add62) + clouds_cell63;
    highp float clouds_perm65 = clouds_perm0(clouds_add64);
    highp float clouds_cellw66 = clouds_cellw4(clouds_w49, clouds_sw52, clouds_wp51);
    highp float clouds_add67 = clouds_perm0(clouds_cell60 + 1.0) + clouds_cell61;
    highp float clouds_add68 = clouds_perm0(clouds_add67) + clouds_cell63;
    highp float clouds_perm69 = clouds_perm0(clouds_add68);
    highp float clouds_sub70 = clouds_sub58 - 1.0;
    highp float clouds_add71 = clouds_perm0(clouds_add62 + 1.0) + clouds_cell63;
    highp float clouds_perm72 = clouds_perm0(clouds_add71);
    highp float clouds_sub73 = clouds_sub56 - 1.0;
    highp float clouds_add74 = clouds_perm0(clouds_add67 + 1.0) + clouds_cell63;
    highp float clouds_perm75 = clouds_perm0(clouds_add74);
    highp float clouds_lerp76 = clouds_lerp2(clouds_fade57, clouds_lerp2(clouds_fade59, clouds_gradw5(clouds_perm0(clouds_perm65 + clouds_cellw66), clouds_sub58, clouds_sub56, clouds_sub54, clouds_sub53), clouds_gradw5(clouds_perm0(clouds_perm69 + clouds_cellw66), clouds_sub70, clouds_sub56, clouds_sub54, clouds_sub53)), clouds_lerp2(clouds_fade59, clouds_gradw5(clouds_perm0(clouds_perm72 + clouds_cellw66), clouds_sub58, clouds_sub73, clouds_sub54, clouds_sub53), clouds_gradw5(clouds_perm0(clouds_perm75 + clouds_cellw66), clouds_sub70, clouds_sub73, clouds_sub54, clouds_sub53)));
    highp float clouds_perm77 = clouds_perm0(clouds_add64 + 1.0);
    highp float clouds_sub78 = clouds_sub54 - 1.0;
    highp float clouds_perm79 = clouds_perm0(clouds_add68 + 1.0);
    highp float clouds_perm80 = clouds_perm0(clouds_add71 + 1.0);
    highp float clouds_perm81 = clouds_perm0(clouds_add74 + 1.0);
    highp float clouds_lerp82 = clouds_lerp2(clouds_fade57, clouds_lerp2(clouds_fade59, clouds_gradw5(clouds_perm0(clouds_perm77 + clouds_cellw66), clouds_sub58, clouds_sub56, clouds_sub78, clouds_sub53), clouds_gradw5(clouds_perm0(clouds_perm79 + clouds_cellw66), clouds_sub70, clouds_sub56, clouds_sub78, clouds_sub53)), clouds_lerp2(clouds_fade59, clouds_gradw5(clouds_perm0(clouds_perm80 + clouds_cellw66), clouds_sub58, clouds_sub73, clouds_sub78, clouds_sub53), clouds_gradw5(clouds_perm0(clouds_perm81 + clouds_cellw66), clouds_sub70, clouds_sub73, clouds_sub78, clouds_sub53)));
    highp float clouds_add83 = clouds_cellw66 + 1.0;
    highp float clouds_sellt84 = clouds_add83 < clouds_wp51 - 0.5 ? clouds_add83 : 0.0;
    highp float clouds_sub85 = clouds_sub53 - 1.0;
    highp float clouds_lerp86 = clouds_lerp2(clouds_fade57, clouds_lerp2(clouds_fade59, clouds_gradw5(clouds_perm0(clouds_perm65 + clouds_sellt84), clouds_sub58, clouds_sub56, clouds_sub54, clouds_sub85), clouds_gradw5(clouds_perm0(clouds_perm69 + clouds_sellt84), clouds_sub70, clouds_sub56, clouds_sub54, clouds_sub85)), clouds_lerp2(clouds_fade59, clouds_gradw5(clouds_perm0(clouds_perm72 + clouds_sellt84), clouds_sub58, clouds_sub73, clouds_sub54, clouds_sub85), clouds_gradw5(clouds_perm0(clouds_perm75 + clouds_sellt84), clouds_sub70, clouds_sub73, clouds_sub54, clouds_sub85)));
    highp float clouds_lerp87 = clouds_lerp2(clouds_fade57, clouds_lerp2(clouds_fade59, clouds_gradw5(clouds_perm0(clouds_perm77 + clouds_sellt84), clouds_sub58, clouds_sub56, clouds_sub78, clouds_sub85), clouds_gradw5(clouds_perm0(clouds_perm79 + clouds_sellt84), clouds_sub70, clouds_sub56, clouds_sub78, clouds_sub85)), clouds_lerp2(clouds_fade59, clouds_gradw5(clouds_perm0(clouds_perm80 + clouds_sellt84), clouds_sub58, clouds_sub73, clouds_sub78, clouds_sub85), clouds_gradw5(clouds_perm0(clouds_perm81 + clouds_sellt84), clouds_sub70, clouds_sub73, clouds_sub78, clouds_sub85)));
    return 0.64 * clouds_lerp2(clouds_fade1(clouds_sub53), clouds_lerp2(clouds_fade55, clouds_lerp76, clouds_lerp82), clouds_lerp2(clouds_fade55, clouds_lerp86, clouds_lerp87));
}

highp float clouds_value(highp vec3 clouds_P, highp float ntime)
{
    highp vec3 clouds_vadd89 = clouds_P * 2.0 + vec3(0.3, 0.1, 0.37);
    highp float clouds_mul90 = 3.0 * ntime;
    highp vec3 clouds_vscale91 = clouds_vadd89 * 2.0;
    highp vec3 clouds_vscale92 = clouds_vadd89 * 4.0;
    highp float clouds_add93 = clouds_snoisew6(clouds_vadd89.x, clouds_vadd89.y, clouds_vadd89.z, clouds_mul90, 0.0, 3.0, 0.0) + 0.5 * clouds_snoisew6(clouds_vscale91.x, clouds_vscale91.y, clouds_vscale91.z, clouds_mul90 * 2.0, 1.0, 3.0, 1.0) + 0.25 * clouds_snoisew6(clouds_vscale92.x, clouds_vscale92.y, clouds_vscale92.z, clouds_mul90 * 4.0, 2.0, 3.0, 2.0);
    highp vec3 clouds_vscale94 = clouds_vadd89 * 8.0;
    highp vec3 clouds_vscale95 = clouds_vadd89 * 16.0;
    highp vec3 clouds_vscale96 = clouds_vadd89 * 32.0;
    highp float clouds_add97 = clouds_add93 + 0.125 * clouds_snoisew6(clouds_vscale94.x, clouds_vscale94.y, clouds_vscale94.z, clouds_mul90 * 8.0, 3.0, 3.0, 0.0) + 0.0625 * clouds_snoisew6(clouds_vscale95.x, clouds_vscale95.y, clouds_vscale95.z, clouds_mul90 * 16.0, 4.0, 3.0, 1.0) + 0.03125 * clouds_snoisew6(clouds_vscale96.x, clouds_vscale96.y, clouds_vscale96.z, clouds_mul90 * 32.0, 5.0, 3.0, 2.0);
    highp vec3 clouds_vscale98 = clouds_vadd89 * 64.0;
    highp float clouds_add99 = 0.5 + 0.8 * (clouds_add97 + 0.015625 * clouds_snoisew6(clouds_vscale98.x, clouds_vscale98.y, clouds_vscale98.z, clouds_mul90 * 64.0, 6.0, 3.0, 0.0));
    highp float clouds_v7 = clouds_add99 < 0.45 ? 0.0 : (clouds_add99 >= 0.95 ? 1.0 : (clouds_add99 - 0.45) / (0.95 - 0.45) * ((clouds_add99 - 0.45) / (0.95 - 0.45)) * (3.0 - 2.0 * ((clouds_add99 - 0.45) / (0.95 - 0.45))));
    return clouds_v7;
}

highp vec3 clouds_color(highp vec3 clouds_P, highp float ntime)
{
    highp vec3 clouds_vadd101 = clouds_P * 2.0 + vec3(0.3, 0.1, 0.37);
    highp float clouds_mul102 = 3.0 * ntime;
    highp vec3 clouds_vscale103 = clouds_vadd101 * 2.0;
    highp vec3 clouds_vscale104 = clouds_vadd101 * 4.0;
    highp float clouds_add105 = clouds_snoisew6(clouds_vadd101.x, clouds_vadd101.y, clouds_vadd101.z, clouds_mul102, 0.0, 3.0, 0.0) + 0.5 * clouds_snoisew6(clouds_vscale103.x, clouds_vscale103.y, clouds_vscale103.z, clouds_mul102 * 2.0, 1.0, 3.0, 1.0) + 0.25 * clouds_snoisew6(clouds_vscale104.x, clouds_vscale104.y, clouds_vscale104.z, clouds_mul102 * 4.0, 2.0, 3.0, 2.0);
    highp vec3 clouds_vscale106 = clouds_vadd101 * 8.0;
    highp vec3 clouds_vscale107 = clouds_vadd101 * 16.0;
    highp vec3 clouds_vscale108 = clouds_vadd101 * 32.0;
    highp float clouds_add109 = clouds_add105 + 0.125 * clouds_snoisew6(clouds_vscale106.x, clouds_vscale106.y, clouds_vscale106.z, clouds_mul102 * 8.0, 3.0, 3.0, 0.0) + 0.0625 * clouds_snoisew6(clouds_vscale107.x, clouds_vscale107.y, clouds_vscale107.z, clouds_mul102 * 16.0, 4.0, 3.0, 1.0) + 0.03125 * clouds_snoisew6(clouds_vscale108.x, clouds_vscale108.y, clouds_vscale108.z, clouds_mul102 * 32.0, 5.0, 3.0, 2.0);
    highp vec3 clouds_vscale110 = clouds_vadd101 * 64.0;
    highp float clouds_add111 = 0.5 + 0.8 * (clouds_add109 + 0.015625 * clouds_snoisew6(clouds_vscale110.x, clouds_vscale110.y, clouds_vscale110.z, clouds_mul102 * 64.0, 6.0, 3.0, 0.0));
    highp float clouds_mul112 = 3.0 * min(max(clouds_add111 < 0.45 ? 0.0 : (clouds_add111 >= 0.95 ? 1.0 : (clouds_add111 - 0.45) / (0.95 - 0.45) * ((clouds_add111 - 0.45) / (0.95 - 0.45)) * (3.0 - 2.0 * ((clouds_add111 - 0.45) / (0.95 - 0.45)))), 0.0), 1.0);
    highp float clouds_min113 = min(floor(clouds_mul112), 2.0);
    highp vec3 clouds_vsellt114 = clouds_min113 < 1.0 ? vec3(0.2, 0.4, 0.85) : (clouds_min113 < 2.0 ? vec3(0.5, 0.65, 0.9) : vec3(0.95, 0.95, 0.97));
    highp vec3 clouds_rgb8 = (clouds_vsellt114 * (-1.0) + (clouds_min113 < 1.0 ? vec3(0.5, 0.65, 0.9) : (clouds_min113 < 2.0 ? vec3(0.95, 0.95, 0.97) : vec3(1.0, 1.0, 1.0)))) * (clouds_mul112 - clouds_min113) + clouds_vsellt114;
    return clouds_rgb8;
}

