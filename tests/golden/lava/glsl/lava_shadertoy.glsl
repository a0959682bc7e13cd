/* texanim Shadertoy form lava (exact mode: the reference noise): generated, do not edit.
 * Paste into Shadertoy's Image tab as it is. The scene's 64 x 64 view is
 * fitted to iResolution; frame i of 4 shows from iTime = i / 24 s, the last
 * one held after the end.
 * Colour is sRGB-encoded, as the 8-bit PNGs of texanim render. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float lava_perm0(highp float lava_v15)
{
    highp float lava_imod16 = lava_v15 - 289.0 * floor((lava_v15 + 0.5) / 289.0);
    highp float lava_mul17 = (34.0 * lava_imod16 + 10.0) * lava_imod16;
    return lava_mul17 - 289.0 * floor((lava_mul17 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float lava_fade1(highp float lava_t19)
{
    return lava_t19 * lava_t19 * lava_t19 * (lava_t19 * (lava_t19 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float lava_lerp2(highp float lava_t21, highp float lava_a22, highp float lava_b23)
{
    return lava_a22 + lava_t21 * (lava_b23 - lava_a22);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float lava_cell3(highp float lava_v25, highp float lava_sm26)
{
    highp float lava_add27 = floor(lava_v25) + lava_sm26;
    highp float lava_sub28 = lava_add27 - 289.0 * floor(lava_add27 * 0.0034602076124567475);
    highp float lava_sellt29 = lava_sub28 < 0.0 ? lava_sub28 + 289.0 : lava_sub28;
    return lava_sellt29 < 288.5 ? lava_sellt29 : lava_sellt29 - 289.0;
}

/* the w cell of v mod the period wp plus sw = seed mod wp */
highp float lava_cellw4(highp float lava_v31, highp float lava_sw32, highp float lava_wp33)
{
    highp float lava_add34 = floor(lava_v31) + lava_sw32;
    highp float lava_sub35 = lava_add34 - lava_wp33 * floor(lava_add34 * (1.0 / lava_wp33));
    highp float lava_sellt36 = lava_sub35 < 0.0 ? lava_sub35 + lava_wp33 : lava_sub35;
    return lava_sellt36 < lava_wp33 - 0.5 ? lava_sellt36 : lava_sellt36 - lava_wp33;
}

/* the 4-D gradient h mod 32 (zero on axis h mod 32 / 8, signs from bits 0, 1, 2) dotted with (x, y, z, w) */
highp float lava_gradw5(highp float lava_h38, highp float lava_x39, highp float lava_y40, highp float lava_z41, highp float lava_w42)
{
    highp float lava_imod43 = lava_h38 - 32.0 * floor((lava_h38 + 0.5) / 32.0);
    highp float lava_floor44 = floor(lava_imod43 * 0.125);
    highp float lava_sub45 = lava_imod43 - 8.0 * lava_floor44;
    highp float lava_sellt46 = lava_floor44 < 0.5 ? lava_y40 : lava_x39;
    highp float lava_floor47 = floor(lava_sub45 * 0.5);
    highp float lava_sellt48 = lava_floor44 < 1.5 ? lava_z41 : lava_y40;
    highp float lava_sellt49 = lava_floor44 < 2.5 ? lava_w42 : lava_z41;
    return (lava_sub45 - 2.0 * floor((lava_sub45 + 0.5) / 2.0) < 0.5 ? lava_sellt46 : -lava_sellt46) + (lava_floor47 - 2.0 * floor((lava_floor47 + 0.5) / 2.0) < 0.5 ? lava_sellt48 : -lava_sellt48) + (floor(lava_sub45 * 0.25) < 0.5 ? lava_sellt49 : -lava_sellt49);
}

/* signed 4-D reference noise 0.64 n in [-1,1], periodic in w with the integer period wp; sm the seed mod 289, sw the seed mod wp */
highp float lava_snoisew6(highp float lava_x51, highp float lava_y52, highp float lava_z53, highp float lava_w54, highp float lava_sm55, highp float lava_wp56, highp float lava_sw57)
{
    highp float lava_sub58 = lava_w54 - floor(lava_w54);
    highp float lava_sub59 = lava_z53 - floor(lava_z53);
    highp float lava_fade60 = lava_fade1(lava_sub59);
    highp float lava_sub61 = lava_y52 - floor(lava_y52);
    highp float lava_fade62 = lava_fade1(lava_sub61);
    highp float lava_sub63 = lava_x51 - floor(lava_x51);
    highp float lava_fade64 = lava_fade1(lava_sub63);
    highp float lava_cell65 = lava_cell3(lava_x51, lava_sm55);
    highp float lava_cell66 = lava_cell3(lava_y52, lava_sm55);
    highp float lava_add67 = lava_perm0(lava_cell65) + lava_cell66;
    highp float lava_cell68 = lava_cell3(lava_z53, lava_sm55);
    highp float lava_add69 = lava_perm0(lava_add67) + lava_cell68;
    highp float lava_perm70 = lava_perm0(lava_add69);
    highp float lava_cellw71 = lava_cellw4(lava_w54, lava_sw57, lava_wp56);
    highp float lava_add72 = lava_perm0(lava_cell65 + 1.0) + lava_cell66;
    highp float lava_add73 = lava_perm0(lava_add72) + lava_cell68;
    highp float lava_perm74 = lava_perm0(lava_add73);
    highp float lava_sub75 = lava_sub63 - 1.0;
    highp float lava_add76 = lava_perm0(lava_add67 + 1.0) + lava_cell68;
    highp float lava_perm77 = lava_perm0(lava_add76);
    highp float lava_sub78 = lava_sub61 - 1.0;
    highp float lava_add79 = lava_perm0(lava_add72 + 1.0) + lava_cell68;
    highp float lava_perm80 = lava_perm0(lava_add79);
    highp float lava_lerp81 = lava_lerp2(lava_fade62, lava_lerp2(lava_fade64, lava_gradw5(lava_perm0(lava_perm70 + lava_cellw71), lava_sub63, lava_sub61, lava_sub59, lava_sub58), lava_gradw5(lava_perm0(lava_perm74 + lava_cellw71), lava_sub75, lava_sub61, lava_sub59, lava_sub58)), lava_lerp2(lava_fade64, lava_gradw5(lava_perm0(lava_perm77 + lava_cellw71), lava_sub63, lava_sub78, lava_sub59, lava_sub58), lava_gradw5(lava_perm0(lava_perm80 + lava_cellw71), lava_sub75, lava_sub78, lava_sub59, lava_sub58)));
    highp float lava_perm82 = lava_perm0(lava_add69 + 1.0);
    highp float lava_sub83 = lava_sub59 - 1.0;
    highp float lava_perm84 = lava_perm0(lava_add73 + 1.0);
    highp float lava_perm85 = lava_perm0(lava_add76 + 1.0);
    highp float lava_perm86 = lava_perm0(lava_add79 + 1.0);
    highp float lava_lerp87 = lava_lerp2(lava_fade62, lava_lerp2(lava_fade64, lava_gradw5(lava_perm0(lava_perm82 + lava_cellw71), lava_sub63, lava_sub61, lava_sub83, lava_sub58), lava_gradw5(lava_perm0(lava_perm84 + lava_cellw71), lava_sub75, lava_sub61, lava_sub83, lava_sub58)), lava_lerp2(lava_fade64, lava_gradw5(lava_perm0(lava_perm85 + lava_cellw71), lava_sub63, lava_sub78, lava_sub83, lava_sub58), lava_gradw5(lava_perm0(lava_perm86 + lava_cellw71), lava_sub75, lava_sub78, lava_sub83, lava_sub58)));
    highp float lava_add88 = lava_cellw71 + 1.0;
    highp float lava_sellt89 = lava_add88 < lava_wp56 - 0.5 ? lava_add88 : 0.0;
    highp float lava_sub90 = lava_sub58 - 1.0;
    highp float lava_lerp91 = lava_lerp2(lava_fade62, lava_lerp2(lava_fade64, lava_gradw5(lava_perm0(lava_perm70 + lava_sellt89), lava_sub63, lava_sub61, lava_sub59, lava_sub90), lava_gradw5(lava_perm0(lava_perm74 + lava_sellt89), lava_sub75, lava_sub61, lava_sub59, lava_sub90)), lava_lerp2(lava_fade64, lava_gradw5(lava_perm0(lava_perm77 + lava_sellt89), lava_sub63, lava_sub78, lava_sub59, lava_sub90), lava_gradw5(lava_perm0(lava_perm80 + lava_sellt89), lava_sub75, lava_sub78, lava_sub59, lava_sub90)));
    highp float lava_lerp92 = lava_lerp2(lava_fade62, lava_lerp2(lava_fade64, lava_gradw5(lava_perm0(lava_perm82 + lava_sellt89), lava_sub63, lava_sub61, lava_sub83, lava_sub90), lava_gradw5(lava_perm0(lava_perm84 + lava_sellt89), lava_sub75, lava_sub61, lava_sub83, lava_sub90)), lava_lerp2(lava_fade64, lava_gradw5(lava_perm0(lava_perm85 + lava_sellt89), lava_sub63, lava_sub78, lava_sub83, lava_sub90), lava_gradw5(lava_perm0(lava_perm86 + lava_sellt89), lava_sub75, lava_sub78, lava_sub83, lava_sub90)));
    return 0.64 * lava_lerp2(lava_fade1(lava_sub58), lava_lerp2(lava_fade60, lava_lerp81, lava_lerp87), lava_lerp2(lava_fade60, lava_lerp91, lava_lerp92));
}

highp vec3 lava_color(highp vec3 lava_P, highp float ntime)
{
    highp vec3 lava_vadd94 = lava_P + vec3(1.0, 0.2, 0.0) * (0.4 * ntime);
    highp vec3 lava_vscale95 = lava_vadd94 * 1.2;
    highp float lava_vx96 = lava_vscale95.x;
    highp float lava_vy97 = lava_vscale95.y;
    highp float lava_vz98 = lava_vscale95.z;
    highp vec3 lava_vec99 = vec3(2.0 * (0.5 + 0.5 * lava_snoisew6(lava_vx96, lava_vy97, lava_vz98, ntime, 0.0, 289.0, 0.0)) - 1.0, 2.0 * (0.5 + 0.5 * lava_snoisew6(lava_vx96, lava_vy97, lava_vz98, ntime, 101.0, 289.0, 101.0)) - 1.0, 2.0 * (0.5 + 0.5 * lava_snoisew6(lava_vx96, lava_vy97, lava_vz98, ntime, 203.0, 289.0, 203.0)) - 1.0);
    highp vec3 lava_vadd100 = (lava_vadd94 + lava_vec99 * 0.15) * 2.0 + vec3(0.0, 0.0, 0.37);
    highp float lava_mul101 = 1.5 * ntime;
    highp vec3 lava_vscale102 = lava_vadd100 * 2.0;
    highp vec3 lava_vscale103 = lava_vadd100 * 4.0;
    highp float lava_add104 = abs(lava_snoisew6(lava_vadd100.x, lava_vadd100.y, lava_vadd100.z, lava_mul101, 0.0, 289.0, 0.0)) + 0.5 * abs(lava_snoisew6(lava_vscale102.x, lava_vscale102.y, lava_vscale102.z, lava_mul101 * 2.0, 1.0, 289.0, 1.0)) + 0.25 * abs(lava_snoisew6(lava_vscale103.x, lava_vscale103.y, lava_vscale103.z, lava_mul101 * 4.0, 2.0, 289.0, 2.0));
    highp vec3 lava_vscale105 = lava_vadd100 * 8.0;
    highp vec3 lava_vscale106 = lava_vadd100 * 16.0;
    highp float lava_add107 = lava_add104 + 0.125 * abs(lava_snoisew6(lava_vscale105.x, lava_vscale105.y, lava_vscale105.z, lava_mul101 * 8.0, 3.0, 289.0, 3.0)) + 0.0625 * abs(lava_snoisew6(lava_vscale106.x, lava_vscale106.y, lava_vscale106.z, lava_mul101 * 16.0, 4.0, 289.0, 4.0));
    highp float lava_mul108 = 4.0 * min(max(2.2 * lava_add107, 0.0), 1.0);
    highp float lava_min109 = min(floor(lava_mul108), 3.0);
    highp vec3 lava_vsellt110 = lava_min109 < 2.0 ? vec3(1.0, 0.95, 0.5) : (lava_min109 < 3.0 ? vec3(1.0, 0.55, 0.05) : vec3(0.75, 0.12, 0.0));
    highp vec3 lava_vscale111 = lava_vsellt110 * (-0.5);
    highp vec3 lava_vsellt112 = lava_min109 < 2.0 ? (lava_min109 < 1.0 ? vec3(1.0, 0.95, 0.5) : vec3(1.0, 0.55, 0.05)) : (lava_min109 < 3.0 ? vec3(0.75, 0.12, 0.0) : vec3(0.25, 0.02, 0.0));
    highp vec3 lava_vsellt113 = lava_min109 < 2.0 ? (lava_min109 < 1.0 ? vec3(1.0, 0.55, 0.05) : vec3(0.75, 0.12, 0.0)) : (lava_min109 < 3.0 ? vec3(0.25, 0.02, 0.0) : vec3(0.05, 0.02, 0.02));
    highp vec3 lava_vsellt114 = lava_min109 < 2.0 ? (lava_min109 < 1.0 ? vec3(0.75, 0.12, 0.0) : vec3(0.25, 0.02, 0.0)) : vec3(0.05, 0.02, 0.02);
    highp float lava_sub115 = lava_mul108 - lava_min109;
    highp vec3 lava_vscale116 = ((lava_vscale111 + lava_vsellt112 * 1.5 + lava_vsellt113 * (-1.5) + lava_vsellt114 * 0.5) * lava_sub115 + (lava_vsellt110 + lava_vsellt112 * (-2.5) + lava_vsellt113 * 2.0 + lava_vsellt114 * (-0.5))) * lava_sub115;
    highp vec3 lava_rgb8 = (lava_vscale116 + (lava_vscale111 + lava_vsellt113 * 0.5)) * lava_sub115 + lava_vsellt112;
    return lava_rgb8;
}

highp float lava_srgb14(highp float v)
{
    v = min(max(v, 0.0), 1.0);
    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    highp float lava_frame10 = floor(iTime * 24.0);
    highp float ntime = min(max(lava_frame10, 0.0), 3.0) / 3.0;
    highp float lava_scale11 = min(iResolution.x / 64.0, iResolution.y / 64.0);
    highp vec2 lava_px12 = (fragCoord - 0.5 * (iResolution.xy - lava_scale11 * vec2(64.0, 64.0))) / lava_scale11;
    bool lava_inside13 = lava_px12.x >= 0.0 && lava_px12.y >= 0.0 && lava_px12.x <= 64.0 && lava_px12.y <= 64.0;
    /* The reference camera: orthographic, down -z onto the plane z = 0;
     * the texture point is the pixel centre on the view window. */
    highp vec3 lava_w120 = vec3((-1.0) + lava_px12.x * 0.03125, (-1.0) + lava_px12.y * 0.03125, 0.0);
    highp vec3 lava_P118 = vec3(lava_w120.x, lava_w120.y, 0.0);
    highp vec3 lava_c119 = lava_color(lava_P118, ntime);
    highp vec3 lava_out9;
    lava_out9 = lava_c119;
    if (!lava_inside13)
        lava_out9 = vec3(0.0);
    fragColor = vec4(lava_srgb14(lava_out9.x), lava_srgb14(lava_out9.y), lava_srgb14(lava_out9.z), 1.0);
}
