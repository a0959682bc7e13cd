/* texanim Shadertoy form ta (exact mode: the reference noise): generated, do not edit.
 * Paste into Shadertoy's Image tab as it is. The scene's 64 x 64 view is
 * fitted to iResolution; frame i of 4 shows from iTime = i / 24 s and the
 * animation loops.
 * Colour is sRGB-encoded, as the 8-bit PNGs of texanim render. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float ta_perm0(highp float ta_v15)
{
    highp float ta_imod16 = ta_v15 - 289.0 * floor((ta_v15 + 0.5) / 289.0);
    highp float ta_mul17 = (34.0 * ta_imod16 + 10.0) * ta_imod16;
    return ta_mul17 - 289.0 * floor((ta_mul17 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float ta_fade1(highp float ta_t19)
{
    return ta_t19 * ta_t19 * ta_t19 * (ta_t19 * (ta_t19 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float ta_lerp2(highp float ta_t21, highp float ta_a22, highp float ta_b23)
{
    return ta_a22 + ta_t21 * (ta_b23 - ta_a22);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float ta_cell3(highp float ta_v25, highp float ta_sm26)
{
    highp float ta_add27 = floor(ta_v25) + ta_sm26;
    highp float ta_sub28 = ta_add27 - 289.0 * floor(ta_add27 * 0.0034602076124567475);
    highp float ta_sellt29 = ta_sub28 < 0.0 ? ta_sub28 + 289.0 : ta_sub28;
    return ta_sellt29 < 288.5 ? ta_sellt29 : ta_sellt29 - 289.0;
}

/* the w cell of v mod the period wp plus sw = seed mod wp */
highp float ta_cellw4(highp float ta_v31, highp float ta_sw32, highp float ta_wp33)
{
    highp float ta_add34 = floor(ta_v31) + ta_sw32;
    highp float ta_sub35 = ta_add34 - ta_wp33 * floor(ta_add34 * (1.0 / ta_wp33));
    highp float ta_sellt36 = ta_sub35 < 0.0 ? ta_sub35 + ta_wp33 : ta_sub35;
    return ta_sellt36 < ta_wp33 - 0.5 ? ta_sellt36 : ta_sellt36 - ta_wp33;
}

/* the 4-D gradient h mod 32 (zero on axis h mod 32 / 8, signs from bits 0, 1, 2) dotted with (x, y, z, w) */
highp float ta_gradw5(highp float ta_h38, highp float ta_x39, highp float ta_y40, highp float ta_z41, highp float ta_w42)
{
    highp float ta_imod43 = ta_h38 - 32.0 * floor((ta_h38 + 0.5) / 32.0);
    highp float ta_floor44 = floor(ta_imod43 * 0.125);
    highp float ta_sub45 = ta_imod43 - 8.0 * ta_floor44;
    highp float ta_sellt46 = ta_floor44 < 0.5 ? ta_y40 : ta_x39;
    highp float ta_floor47 = floor(ta_sub45 * 0.5);
    highp float ta_sellt48 = ta_floor44 < 1.5 ? ta_z41 : ta_y40;
    highp float ta_sellt49 = ta_floor44 < 2.5 ? ta_w42 : ta_z41;
    return (ta_sub45 - 2.0 * floor((ta_sub45 + 0.5) / 2.0) < 0.5 ? ta_sellt46 : -ta_sellt46) + (ta_floor47 - 2.0 * floor((ta_floor47 + 0.5) / 2.0) < 0.5 ? ta_sellt48 : -ta_sellt48) + (floor(ta_sub45 * 0.25) < 0.5 ? ta_sellt49 : -ta_sellt49);
}

/* signed 4-D reference noise 0.64 n in [-1,1], periodic in w with the integer period wp; sm the seed mod 289, sw the seed mod wp */
highp float ta_snoisew6(highp float ta_x51, highp float ta_y52, highp float ta_z53, highp float ta_w54, highp float ta_sm55, highp float ta_wp56, highp float ta_sw57)
{
    highp float ta_sub58 = ta_w54 - floor(ta_w54);
    highp float ta_sub59 = ta_z53 - floor(ta_z53);
    highp float ta_fade60 = ta_fade1(ta_sub59);
    highp float ta_sub61 = ta_y52 - floor(ta_y52);
    highp float ta_fade62 = ta_fade1(ta_sub61);
    highp float ta_sub63 = ta_x51 - floor(ta_x51);
    highp float ta_fade64 = ta_fade1(ta_sub63);
    highp float ta_cell65 = ta_cell3(ta_x51, ta_sm55);
    highp float ta_cell66 = ta_cell3(ta_y52, ta_sm55);
    highp float ta_add67 = ta_perm0(ta_cell65) + ta_cell66;
    highp float ta_cell68 = ta_cell3(ta_z53, ta_sm55);
    highp float ta_add69 = ta_perm0(ta_add67) + ta_cell68;
    highp float ta_perm70 = ta_perm0(ta_add69);
    highp float ta_cellw71 = ta_cellw4(ta_w54, ta_sw57, ta_wp56);
    highp float ta_add72 = ta_perm0(ta_cell65 + 1.0) + ta_cell66;
    highp float ta_add73 = ta_perm0(ta_add72) + ta_cell68;
    highp float ta_perm74 = ta_perm0(ta_add73);
    highp float ta_sub75 = ta_sub63 - 1.0;
    highp float ta_add76 = ta_perm0(ta_add67 + 1.0) + ta_cell68;
    highp float ta_perm77 = ta_perm0(ta_add76);
    highp float ta_sub78 = ta_sub61 - 1.0;
    highp float ta_add79 = ta_perm0(ta_add72 + 1.0) + ta_cell68;
    highp float ta_perm80 = ta_perm0(ta_add79);
    highp float ta_lerp81 = ta_lerp2(ta_fade62, ta_lerp2(ta_fade64, ta_gradw5(ta_perm0(ta_perm70 + ta_cellw71), ta_sub63, ta_sub61, ta_sub59, ta_sub58), ta_gradw5(ta_perm0(ta_perm74 + ta_cellw71), ta_sub75, ta_sub61, ta_sub59, ta_sub58)), ta_lerp2(ta_fade64, ta_gradw5(ta_perm0(ta_perm77 + ta_cellw71), ta_sub63, ta_sub78, ta_sub59, ta_sub58), ta_gradw5(ta_perm0(ta_perm80 + ta_cellw71), ta_sub75, ta_sub78, ta_sub59, ta_sub58)));
    highp float ta_perm82 = ta_perm0(ta_add69 + 1.0);
    highp float ta_sub83 = ta_sub59 - 1.0;
    highp float ta_perm84 = ta_perm0(ta_add73 + 1.0);
    highp float ta_perm85 = ta_perm0(ta_add76 + 1.0);
    highp float ta_perm86 = ta_perm0(ta_add79 + 1.0);
    highp float ta_lerp87 = ta_lerp2(ta_fade62, ta_lerp2(ta_fade64, ta_gradw5(ta_perm0(ta_perm82 + ta_cellw71), ta_sub63, ta_sub61, ta_sub83, ta_sub58), ta_gradw5(ta_perm0(ta_perm84 + ta_cellw71), ta_sub75, ta_sub61, ta_sub83, ta_sub58)), ta_lerp2(ta_fade64, ta_gradw5(ta_perm0(ta_perm85 + ta_cellw71), ta_sub63, ta_sub78, ta_sub83, ta_sub58), ta_gradw5(ta_perm0(ta_perm86 + ta_cellw71), ta_sub75, ta_sub78, ta_sub83, ta_sub58)));
    highp float ta_add88 = ta_cellw71 + 1.0;
    highp float ta_sellt89 = ta_add88 < ta_wp56 - 0.5 ? ta_add88 : 0.0;
    highp float ta_sub90 = ta_sub58 - 1.0;
    highp float ta_lerp91 = ta_lerp2(ta_fade62, ta_lerp2(ta_fade64, ta_gradw5(ta_perm0(ta_perm70 + ta_sellt89), ta_sub63, ta_sub61, ta_sub59, ta_sub90), ta_gradw5(ta_perm0(ta_perm74 + ta_sellt89), ta_sub75, ta_sub61, ta_sub59, ta_sub90)), ta_lerp2(ta_fade64, ta_gradw5(ta_perm0(ta_perm77 + ta_sellt89), ta_sub63, ta_sub78, ta_sub59, ta_sub90), ta_gradw5(ta_perm0(ta_perm80 + ta_sellt89), ta_sub75, ta_sub78, ta_sub59, ta_sub90)));
    highp float ta_lerp92 = ta_lerp2(ta_fade62, ta_lerp2(ta_fade64, ta_gradw5(ta_perm0(ta_perm82 + ta_sellt89), ta_sub63, ta_sub61, ta_sub83, ta_sub90), ta_gradw5(ta_perm0(ta_perm84 + ta_sellt89), ta_sub75, ta_sub61, ta_sub83, ta_sub90)), ta_lerp2(ta_fade64, ta_gradw5(ta_perm0(ta_perm85 + ta_sellt89), ta_sub63, ta_sub78, ta_sub83, ta_sub90), ta_gradw5(ta_perm0(ta_perm86 + ta_sellt89), ta_sub75, ta_sub78, ta_sub83, ta_sub90)));
    return 0.64 * ta_lerp2(ta_fade1(ta_sub58), ta_lerp2(ta_fade60, ta_lerp81, ta_lerp87), ta_lerp2(ta_fade60, ta_lerp91, ta_lerp92));
}

highp vec3 ta_color(highp vec3 ta_P, highp float ntime)
{
    highp vec3 ta_vadd94 = ta_P * 2.0 + vec3(0.3, 0.1, 0.37);
    highp float ta_mul95 = 3.0 * ntime;
    highp vec3 ta_vscale96 = ta_vadd94 * 2.0;
    highp vec3 ta_vscale97 = ta_vadd94 * 4.0;
    highp float ta_add98 = ta_snoisew6(ta_vadd94.x, ta_vadd94.y, ta_vadd94.z, ta_mul95, 0.0, 3.0, 0.0) + 0.5 * ta_snoisew6(ta_vscale96.x, ta_vscale96.y, ta_vscale96.z, ta_mul95 * 2.0, 1.0, 3.0, 1.0) + 0.25 * ta_snoisew6(ta_vscale97.x, ta_vscale97.y, ta_vscale97.z, ta_mul95 * 4.0, 2.0, 3.0, 2.0);
    highp vec3 ta_vscale99 = ta_vadd94 * 8.0;
    highp vec3 ta_vscale100 = ta_vadd94 * 16.0;
    highp vec3 ta_vscale101 = ta_vadd94 * 32.0;
    highp float ta_add102 = ta_add98 + 0.125 * ta_snoisew6(ta_vscale99.x, ta_vscale99.y, ta_vscale99.z, ta_mul95 * 8.0, 3.0, 3.0, 0.0) + 0.0625 * ta_snoisew6(ta_vscale100.x, ta_vscale100.y, ta_vscale100.z, ta_mul95 * 16.0, 4.0, 3.0, 1.0) + 0.03125 * ta_snoisew6(ta_vscale101.x, ta_vscale101.y, ta_vscale101.z, ta_mul95 * 32.0, 5.0, 3.0, 2.0);
    highp vec3 ta_vscale103 = ta_vadd94 * 64.0;
    highp float ta_add104 = 0.5 + 0.8 * (ta_add102 + 0.015625 * ta_snoisew6(ta_vscale103.x, ta_vscale103.y, ta_vscale103.z, ta_mul95 * 64.0, 6.0, 3.0, 0.0));
    highp float ta_mul105 = 3.0 * min(max(ta_add104 < 0.45 ? 0.0 : (ta_add104 >= 0.95 ? 1.0 : (ta_add104 - 0.45) / (0.95 - 0.45) * ((ta_add104 - 0.45) / (0.95 - 0.45)) * (3.0 - 2.0 * ((ta_add104 - 0.45) / (0.95 - 0.45)))), 0.0), 1.0);
    highp float ta_min106 = min(floor(ta_mul105), 2.0);
    highp vec3 ta_vsellt107 = ta_min106 < 1.0 ? vec3(0.2, 0.4, 0.85) : (ta_min106 < 2.0 ? vec3(0.5, 0.65, 0.9) : vec3(0.95, 0.95, 0.97));
    highp vec3 ta_rgb8 = (ta_vsellt107 * (-1.0) + (ta_min106 < 1.0 ? vec3(0.5, 0.65, 0.9) : (ta_min106 < 2.0 ? vec3(0.95, 0.95, 0.97) : vec3(1.0, 1.0, 1.0)))) * (ta_mul105 - ta_min106) + ta_vsellt107;
    return ta_rgb8;
}

highp float ta_srgb14(highp float v)
{
    v = min(max(v, 0.0), 1.0);
    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    highp float ta_frame10 = floor(iTime * 24.0);
    highp float ntime = mod(ta_frame10, 4.0) / 4.0;
    highp float ta_scale11 = min(iResolution.x / 64.0, iResolution.y / 64.0);
    highp vec2 ta_px12 = (fragCoord - 0.5 * (iResolution.xy - ta_scale11 * vec2(64.0, 64.0))) / ta_scale11;
    bool ta_inside13 = ta_px12.x >= 0.0 && ta_px12.y >= 0.0 && ta_px12.x <= 64.0 && ta_px12.y <= 64.0;
    /* The reference camera: orthographic, down -z onto the plane z = 0;
     * the texture point is the pixel centre on the view window. */
    highp vec3 ta_w111 = vec3((-1.0) + ta_px12.x * 0.03125, (-1.0) + ta_px12.y * 0.03125, 0.0);
    highp vec3 ta_P109 = vec3(ta_w111.x, ta_w111.y, 0.0);
    highp vec3 ta_c110 = ta_color(ta_P109, ntime);
    highp vec3 ta_out9;
    ta_out9 = ta_c110;
    if (!ta_inside13)
        ta_out9 = vec3(0.0);
    fragColor = vec4(ta_srgb14(ta_out9.x), ta_srgb14(ta_out9.y), ta_srgb14(ta_out9.z), 1.0);
}
