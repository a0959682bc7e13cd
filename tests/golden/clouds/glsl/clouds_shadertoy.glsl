/* texanim Shadertoy form clouds (exact mode: the reference noise): generated, do not edit.
 * Paste into Shadertoy's Image tab as it is. The scene's 64 x 64 view is
 * fitted to iResolution; frame i of 4 shows from iTime = i / 24 s and the
 * animation loops.
 * Colour is sRGB-encoded, as the 8-bit PNGs of texanim render. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float clouds_perm0(highp float clouds_v15)
{
    highp float clouds_imod16 = clouds_v15 - 289.0 * floor((clouds_v15 + 0.5) / 289.0);
    highp float clouds_mul17 = (34.0 * clouds_imod16 + 10.0) * clouds_imod16;
    return clouds_mul17 - 289.0 * floor((clouds_mul17 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float clouds_fade1(highp float clouds_t19)
{
    return clouds_t19 * clouds_t19 * clouds_t19 * (clouds_t19 * (clouds_t19 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float clouds_lerp2(highp float clouds_t21, highp float clouds_a22, highp float clouds_b23)
{
    return clouds_a22 + clouds_t21 * (clouds_b23 - clouds_a22);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float clouds_cell3(highp float clouds_v25, highp float clouds_sm26)
{
    highp float clouds_add27 = floor(clouds_v25) + clouds_sm26;
    highp float clouds_sub28 = clouds_add27 - 289.0 * floor(clouds_add27 * 0.0034602076124567475);
    highp float clouds_sellt29 = clouds_sub28 < 0.0 ? clouds_sub28 + 289.0 : clouds_sub28;
    return clouds_sellt29 < 288.5 ? clouds_sellt29 : clouds_sellt29 - 289.0;
}

/* the w cell of v mod the period wp plus sw = seed mod wp */
highp float clouds_cellw4(highp float clouds_v31, highp float clouds_sw32, highp float clouds_wp33)
{
    highp float clouds_add34 = floor(clouds_v31) + clouds_sw32;
    highp float clouds_sub35 = clouds_add34 - clouds_wp33 * floor(clouds_add34 * (1.0 / clouds_wp33));
    highp float clouds_sellt36 = clouds_sub35 < 0.0 ? clouds_sub35 + clouds_wp33 : clouds_sub35;
    return clouds_sellt36 < clouds_wp33 - 0.5 ? clouds_sellt36 : clouds_sellt36 - clouds_wp33;
}

/* the 4-D gradient h mod 32 (zero on axis h mod 32 / 8, signs from bits 0, 1, 2) dotted with (x, y, z, w) */
highp float clouds_gradw5(highp float clouds_h38, highp float clouds_x39, highp float clouds_y40, highp float clouds_z41, highp float clouds_w42)
{
    highp float clouds_imod43 = clouds_h38 - 32.0 * floor((clouds_h38 + 0.5) / 32.0);
    highp float clouds_floor44 = floor(clouds_imod43 * 0.125);
    highp float clouds_sub45 = clouds_imod43 - 8.0 * clouds_floor44;
    highp float clouds_sellt46 = clouds_floor44 < 0.5 ? clouds_y40 : clouds_x39;
    highp float clouds_floor47 = floor(clouds_sub45 * 0.5);
    highp float clouds_sellt48 = clouds_floor44 < 1.5 ? clouds_z41 : clouds_y40;
    highp float clouds_sellt49 = clouds_floor44 < 2.5 ? clouds_w42 : clouds_z41;
    return (clouds_sub45 - 2.0 * floor((clouds_sub45 + 0.5) / 2.0) < 0.5 ? clouds_sellt46 : -clouds_sellt46) + (clouds_floor47 - 2.0 * floor((clouds_floor47 + 0.5) / 2.0) < 0.5 ? clouds_sellt48 : -clouds_sellt48) + (floor(clouds_sub45 * 0.25) < 0.5 ? clouds_sellt49 : -clouds_sellt49);
}

/* signed 4-D reference noise 0.64 n in [-1,1], periodic in w with the integer period wp; sm the seed mod 289, sw the seed mod wp */
highp float clouds_snoisew6(highp float clouds_x51, highp float clouds_y52, highp float clouds_z53, highp float clouds_w54, highp float clouds_sm55, highp float clouds_wp56, highp float clouds_sw57)
{
    highp float clouds_sub58 = clouds_w54 - floor(clouds_w54);
    highp float clouds_sub59 = clouds_z53 - floor(clouds_z53);
    highp float clouds_fade60 = clouds_fade1(clouds_sub59);
    highp float clouds_sub61 = clouds_y52 - floor(clouds_y52);
    highp float clouds_fade62 = clouds_fade1(clouds_sub61);
    highp float clouds_sub63 = clouds_x51 - floor(clouds_x51);
    highp float clouds_fade64 = clouds_fade1(clouds_sub63);
    highp float clouds_cell65 = clouds_cell3(clouds_x51, clouds_sm55);
    highp float clouds_cell66 = clouds_cell3(clouds_y52, clouds_sm55);
    highp float clouds_add67 = clouds_perm0(clouds_cell65) + clouds_cell66;
    highp float clouds_cell68 = clouds_cell3(clouds_z53, clouds_sm55);
    highp float clouds_add69 = clouds_perm0(clouds_add67) + clouds_cell68;
    highp float clouds_perm70 = clouds_perm0(clouds_add69);
    highp float clouds_cellw71 = clouds_cellw4(clouds_w54, clouds_sw57, clouds_wp56);
    highp float clouds_add72 = clouds_perm0(clouds_cell65 + 1.0) + clouds_cell66;
    highp float clouds_add73 = clouds_perm0(clouds_add72) + clouds_cell68;
    highp float clouds_perm74 = clouds_perm0(clouds_add73);
    highp float clouds_sub75 = clouds_sub63 - 1.0;
    highp float clouds_add76 = clouds_perm0(clouds_add67 + 1.0) + clouds_cell68;
    highp float clouds_perm77 = clouds_perm0(clouds_add76);
    highp float clouds_sub78 = clouds_sub61 - 1.0;
    highp float clouds_add79 = clouds_perm0(clouds_add72 + 1.0) + clouds_cell68;
    highp float clouds_perm80 = clouds_perm0(clouds_add79);
    highp float clouds_lerp81 = clouds_lerp2(clouds_fade62, clouds_lerp2(clouds_fade64, clouds_gradw5(clouds_perm0(clouds_perm70 + clouds_cellw71), clouds_sub63, clouds_sub61, clouds_sub59, clouds_sub58), clouds_gradw5(clouds_perm0(clouds_perm74 + clouds_cellw71), clouds_sub75, clouds_sub61, clouds_sub59, clouds_sub58)), clouds_lerp2(clouds_fade64, clouds_gradw5(clouds_perm0(clouds_perm77 + clouds_cellw71), clouds_sub63, clouds_sub78, clouds_sub59, clouds_sub58), clouds_gradw5(clouds_perm0(clouds_perm80 + clouds_cellw71), clouds_sub75, clouds_sub78, clouds_sub59, clouds_sub58)));
    highp float clouds_perm82 = clouds_perm0(clouds_add69 + 1.0);
    highp float clouds_sub83 = clouds_sub59 - 1.0;
    highp float clouds_perm84 = clouds_perm0(clouds_add73 + 1.0);
    highp float clouds_perm85 = clouds_perm0(clouds_add76 + 1.0);
    highp float clouds_perm86 = clouds_perm0(clouds_add79 + 1.0);
    highp float clouds_lerp87 = clouds_lerp2(clouds_fade62, clouds_lerp2(clouds_fade64, clouds_gradw5(clouds_perm0(clouds_perm82 + clouds_cellw71), clouds_sub63, clouds_sub61, clouds_sub83, clouds_sub58), clouds_gradw5(clouds_perm0(clouds_perm84 + clouds_cellw71), clouds_sub75, clouds_sub61, clouds_sub83, clouds_sub58)), clouds_lerp2(clouds_fade64, clouds_gradw5(clouds_perm0(clouds_perm85 + clouds_cellw71), clouds_sub63, clouds_sub78, clouds_sub83, clouds_sub58), clouds_gradw5(clouds_perm0(clouds_perm86 + clouds_cellw71), clouds_sub75, clouds_sub78, clouds_sub83, clouds_sub58)));
    highp float clouds_add88 = clouds_cellw71 + 1.0;
    highp float clouds_sellt89 = clouds_add88 < clouds_wp56 - 0.5 ? clouds_add88 : 0.0;
    highp float clouds_sub90 = clouds_sub58 - 1.0;
    highp float clouds_lerp91 = clouds_lerp2(clouds_fade62, clouds_lerp2(clouds_fade64, clouds_gradw5(clouds_perm0(clouds_perm70 + clouds_sellt89), clouds_sub63, clouds_sub61, clouds_sub59, clouds_sub90), clouds_gradw5(clouds_perm0(clouds_perm74 + clouds_sellt89), clouds_sub75, clouds_sub61, clouds_sub59, clouds_sub90)), clouds_lerp2(clouds_fade64, clouds_gradw5(clouds_perm0(clouds_perm77 + clouds_sellt89), clouds_sub63, clouds_sub78, clouds_sub59, clouds_sub90), clouds_gradw5(clouds_perm0(clouds_perm80 + clouds_sellt89), clouds_sub75, clouds_sub78, clouds_sub59, clouds_sub90)));
    highp float clouds_lerp92 = clouds_lerp2(clouds_fade62, clouds_lerp2(clouds_fade64, clouds_gradw5(clouds_perm0(clouds_perm82 + clouds_sellt89), clouds_sub63, clouds_sub61, clouds_sub83, clouds_sub90), clouds_gradw5(clouds_perm0(clouds_perm84 + clouds_sellt89), clouds_sub75, clouds_sub61, clouds_sub83, clouds_sub90)), clouds_lerp2(clouds_fade64, clouds_gradw5(clouds_perm0(clouds_perm85 + clouds_sellt89), clouds_sub63, clouds_sub78, clouds_sub83, clouds_sub90), clouds_gradw5(clouds_perm0(clouds_perm86 + clouds_sellt89), clouds_sub75, clouds_sub78, clouds_sub83, clouds_sub90)));
    return 0.64 * clouds_lerp2(clouds_fade1(clouds_sub58), clouds_lerp2(clouds_fade60, clouds_lerp81, clouds_lerp87), clouds_lerp2(clouds_fade60, clouds_lerp91, clouds_lerp92));
}

highp vec3 clouds_color(highp vec3 clouds_P, highp float ntime)
{
    highp vec3 clouds_vadd94 = clouds_P * 2.0 + vec3(0.3, 0.1, 0.37);
    highp float clouds_mul95 = 3.0 * ntime;
    highp vec3 clouds_vscale96 = clouds_vadd94 * 2.0;
    highp vec3 clouds_vscale97 = clouds_vadd94 * 4.0;
    highp float clouds_add98 = clouds_snoisew6(clouds_vadd94.x, clouds_vadd94.y, clouds_vadd94.z, clouds_mul95, 0.0, 3.0, 0.0) + 0.5 * clouds_snoisew6(clouds_vscale96.x, clouds_vscale96.y, clouds_vscale96.z, clouds_mul95 * 2.0, 1.0, 3.0, 1.0) + 0.25 * clouds_snoisew6(clouds_vscale97.x, clouds_vscale97.y, clouds_vscale97.z, clouds_mul95 * 4.0, 2.0, 3.0, 2.0);
    highp vec3 clouds_vscale99 = clouds_vadd94 * 8.0;
    highp vec3 clouds_vscale100 = clouds_vadd94 * 16.0;
    highp vec3 clouds_vscale101 = clouds_vadd94 * 32.0;
    highp float clouds_add102 = clouds_add98 + 0.125 * clouds_snoisew6(clouds_vscale99.x, clouds_vscale99.y, clouds_vscale99.z, clouds_mul95 * 8.0, 3.0, 3.0, 0.0) + 0.0625 * clouds_snoisew6(clouds_vscale100.x, clouds_vscale100.y, clouds_vscale100.z, clouds_mul95 * 16.0, 4.0, 3.0, 1.0) + 0.03125 * clouds_snoisew6(clouds_vscale101.x, clouds_vscale101.y, clouds_vscale101.z, clouds_mul95 * 32.0, 5.0, 3.0, 2.0);
    highp vec3 clouds_vscale103 = clouds_vadd94 * 64.0;
    highp float clouds_add104 = 0.5 + 0.8 * (clouds_add102 + 0.015625 * clouds_snoisew6(clouds_vscale103.x, clouds_vscale103.y, clouds_vscale103.z, clouds_mul95 * 64.0, 6.0, 3.0, 0.0));
    highp float clouds_mul105 = 3.0 * min(max(clouds_add104 < 0.45 ? 0.0 : (clouds_add104 >= 0.95 ? 1.0 : (clouds_add104 - 0.45) / (0.95 - 0.45) * ((clouds_add104 - 0.45) / (0.95 - 0.45)) * (3.0 - 2.0 * ((clouds_add104 - 0.45) / (0.95 - 0.45)))), 0.0), 1.0);
    highp float clouds_min106 = min(floor(clouds_mul105), 2.0);
    highp vec3 clouds_vsellt107 = clouds_min106 < 1.0 ? vec3(0.2, 0.4, 0.85) : (clouds_min106 < 2.0 ? vec3(0.5, 0.65, 0.9) : vec3(0.95, 0.95, 0.97));
    highp vec3 clouds_rgb8 = (clouds_vsellt107 * (-1.0) + (clouds_min106 < 1.0 ? vec3(0.5, 0.65, 0.9) : (clouds_min106 < 2.0 ? vec3(0.95, 0.95, 0.97) : vec3(1.0, 1.0, 1.0)))) * (clouds_mul105 - clouds_min106) + clouds_vsellt107;
    return clouds_rgb8;
}

highp float clouds_srgb14(highp float v)
{
    v = min(max(v, 0.0), 1.0);
    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    highp float clouds_frame10 = floor(iTime * 24.0);
    highp float ntime = mod(clouds_frame10, 4.0) / 4.0;
    highp float clouds_scale11 = min(iResolution.x / 64.0, iResolution.y / 64.0);
    highp vec2 clouds_px12 = (fragCoord - 0.5 * (iResolution.xy - clouds_scale11 * vec2(64.0, 64.0))) / clouds_scale11;
    bool clouds_inside13 = clouds_px12.x >= 0.0 && clouds_px12.y >= 0.0 && clouds_px12.x <= 64.0 && clouds_px12.y <= 64.0;
    /* The reference camera: orthographic, down -z onto the plane z = 0;
     * the texture point is the pixel centre on the view window. */
    highp vec3 clouds_w111 = vec3((-1.0) + clouds_px12.x * 0.03125, (-1.0) + clouds_px12.y * 0.03125, 0.0);
    highp vec3 clouds_P109 = vec3(clouds_w111.x, clouds_w111.y, 0.0);
    highp vec3 clouds_c110 = clouds_color(clouds_P109, ntime);
    highp vec3 clouds_out9;
    clouds_out9 = clouds_c110;
    if (!clouds_inside13)
        clouds_out9 = vec3(0.0);
    fragColor = vec4(clouds_srgb14(clouds_out9.x), clouds_srgb14(clouds_out9.y), clouds_srgb14(clouds_out9.z), 1.0);
}
