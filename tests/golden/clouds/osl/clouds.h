/* texanim OSL include clouds (exact mode: the reference noise): generated, do not edit.
 * #include it in a shader, then call
 *   float clouds_value(point P, float ntime, ...)  the texture value
 *   color clouds_color(point P, float ntime, ...)  its linear colour
 * with ntime the normalised time in [0,1] and P in the texture's space
 * (e.g. transform("object", P)); the exposed parameters follow ntime. Every
 * name starts with clouds_. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
float clouds_perm0(float clouds_v7)
{
    float clouds_imod8 = clouds_v7 - 289.0 * floor((clouds_v7 + 0.5) / 289.0);
    float clouds_mul9 = (34.0 * clouds_imod8 + 10.0) * clouds_imod8;
    return clouds_mul9 - 289.0 * floor((clouds_mul9 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
float clouds_fade1(float clouds_t11)
{
    return clouds_t11 * clouds_t11 * clouds_t11 * (clouds_t11 * (clouds_t11 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
float clouds_lerp2(float clouds_t13, float clouds_a14, float clouds_b15)
{
    return clouds_a14 + clouds_t13 * (clouds_b15 - clouds_a14);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
float clouds_cell3(float clouds_v17, float clouds_sm18)
{
    float clouds_add19 = floor(clouds_v17) + clouds_sm18;
    float clouds_sub20 = clouds_add19 - 289.0 * floor(clouds_add19 * 0.0034602076124567475);
    float clouds_sellt21 = clouds_sub20 < 0.0 ? clouds_sub20 + 289.0 : clouds_sub20;
    return clouds_sellt21 < 288.5 ? clouds_sellt21 : clouds_sellt21 - 289.0;
}

/* the w cell of v mod the period wp plus sw = seed mod wp */
float clouds_cellw4(float clouds_v23, float clouds_sw24, float clouds_wp25)
{
    float clouds_add26 = floor(clouds_v23) + clouds_sw24;
    float clouds_sub27 = clouds_add26 - clouds_wp25 * floor(clouds_add26 * (1.0 / clouds_wp25));
    float clouds_sellt28 = clouds_sub27 < 0.0 ? clouds_sub27 + clouds_wp25 : clouds_sub27;
    return clouds_sellt28 < clouds_wp25 - 0.5 ? clouds_sellt28 : clouds_sellt28 - clouds_wp25;
}

/* the 4-D gradient h mod 32 (zero on axis h mod 32 / 8, signs from bits 0, 1, 2) dotted with (x, y, z, w) */
float clouds_gradw5(float clouds_h30, float clouds_x31, float clouds_y32, float clouds_z33, float clouds_w34)
{
    float clouds_imod35 = clouds_h30 - 32.0 * floor((clouds_h30 + 0.5) / 32.0);
    float clouds_floor36 = floor(clouds_imod35 * 0.125);
    float clouds_sub37 = clouds_imod35 - 8.0 * clouds_floor36;
    float clouds_sellt38 = clouds_floor36 < 0.5 ? clouds_y32 : clouds_x31;
    float clouds_floor39 = floor(clouds_sub37 * 0.5);
    float clouds_sellt40 = clouds_floor36 < 1.5 ? clouds_z33 : clouds_y32;
    float clouds_sellt41 = clouds_floor36 < 2.5 ? clouds_w34 : clouds_z33;
    return (clouds_sub37 - 2.0 * floor((clouds_sub37 + 0.5) / 2.0) < 0.5 ? clouds_sellt38 : -clouds_sellt38) + (clouds_floor39 - 2.0 * floor((clouds_floor39 + 0.5) / 2.0) < 0.5 ? clouds_sellt40 : -clouds_sellt40) + (floor(clouds_sub37 * 0.25) < 0.5 ? clouds_sellt41 : -clouds_sellt41);
}

/* signed 4-D reference noise 0.64 n in [-1,1], periodic in w with the integer period wp; sm the seed mod 289, sw the seed mod wp */
float clouds_snoisew6(float clouds_x43, float clouds_y44, float clouds_z45, float clouds_w46, float clouds_sm47, float clouds_wp48, float clouds_sw49)
{
    float clouds_sub50 = clouds_w46 - floor(clouds_w46);
    float clouds_sub51 = clouds_z45 - floor(clouds_z45);
    float clouds_fade52 = clouds_fade1(clouds_sub51);
    float clouds_sub53 = clouds_y44 - floor(clouds_y44);
    float clouds_fade54 = clouds_fade1(clouds_sub53);
    float clouds_sub55 = clouds_x43 - floor(clouds_x43);
    float clouds_fade56 = clouds_fade1(clouds_sub55);
    float clouds_cell57 = clouds_cell3(clouds_x43, clouds_sm47);
    float clouds_cell58 = clouds_cell3(clouds_y44, clouds_sm47);
    float clouds_add59 = clouds_perm0(clouds_cell57) + clouds_cell58;
    float clouds_cell60 = clouds_cell3(clouds_z45, clouds_sm47);
    float clouds_add61 = clouds_perm0(clouds_add59) + clouds_cell60;
    float clouds_perm62 = clouds_perm0(clouds_add61);
    float clouds_cellw63 = clouds_cellw4(clouds_w46, clouds_sw49, clouds_wp48);
    float clouds_add64 = clouds_perm0(clouds_cell57 + 1.0) + clouds_cell58;
    float clouds_add65 = clouds_perm0(clouds_add64) + clouds_cell60;
    float clouds_perm66 = clouds_perm0(clouds_add65);
    float clouds_sub67 = clouds_sub55 - 1.0;
    float clouds_add68 = clouds_perm0(clouds_add59 + 1.0) + clouds_cell60;
    float clouds_perm69 = clouds_perm0(clouds_add68);
    float clouds_sub70 = clouds_sub53 - 1.0;
    float clouds_add71 = clouds_perm0(clouds_add64 + 1.0) + clouds_cell60;
    float clouds_perm72 = clouds_perm0(clouds_add71);
    float clouds_lerp73 = clouds_lerp2(clouds_fade54, clouds_lerp2(clouds_fade56, clouds_gradw5(clouds_perm0(clouds_perm62 + clouds_cellw63), clouds_sub55, clouds_sub53, clouds_sub51, clouds_sub50), clouds_gradw5(clouds_perm0(clouds_perm66 + clouds_cellw63), clouds_sub67, clouds_sub53, clouds_sub51, clouds_sub50)), clouds_lerp2(clouds_fade56, clouds_gradw5(clouds_perm0(clouds_perm69 + clouds_cellw63), clouds_sub55, clouds_sub70, clouds_sub51, clouds_sub50), clouds_gradw5(clouds_perm0(clouds_perm72 + clouds_cellw63), clouds_sub67, clouds_sub70, clouds_sub51, clouds_sub50)));
    float clouds_perm74 = clouds_perm0(clouds_add61 + 1.0);
    float clouds_sub75 = clouds_sub51 - 1.0;
    float clouds_perm76 = clouds_perm0(clouds_add65 + 1.0);
    float clouds_perm77 = clouds_perm0(clouds_add68 + 1.0);
    float clouds_perm78 = clouds_perm0(clouds_add71 + 1.0);
    float clouds_lerp79 = clouds_lerp2(clouds_fade54, clouds_lerp2(clouds_fade56, clouds_gradw5(clouds_perm0(clouds_perm74 + clouds_cellw63), clouds_sub55, clouds_sub53, clouds_sub75, clouds_sub50), clouds_gradw5(clouds_perm0(clouds_perm76 + clouds_cellw63), clouds_sub67, clouds_sub53, clouds_sub75, clouds_sub50)), clouds_lerp2(clouds_fade56, clouds_gradw5(clouds_perm0(clouds_perm77 + clouds_cellw63), clouds_sub55, clouds_sub70, clouds_sub75, clouds_sub50), clouds_gradw5(clouds_perm0(clouds_perm78 + clouds_cellw63), clouds_sub67, clouds_sub70, clouds_sub75, clouds_sub50)));
    float clouds_add80 = clouds_cellw63 + 1.0;
    float clouds_sellt81 = clouds_add80 < clouds_wp48 - 0.5 ? clouds_add80 : 0.0;
    float clouds_sub82 = clouds_sub50 - 1.0;
    float clouds_lerp83 = clouds_lerp2(clouds_fade54, clouds_lerp2(clouds_fade56, clouds_gradw5(clouds_perm0(clouds_perm62 + clouds_sellt81), clouds_sub55, clouds_sub53, clouds_sub51, clouds_sub82), clouds_gradw5(clouds_perm0(clouds_perm66 + clouds_sellt81), clouds_sub67, clouds_sub53, clouds_sub51, clouds_sub82)), clouds_lerp2(clouds_fade56, clouds_gradw5(clouds_perm0(clouds_perm69 + clouds_sellt81), clouds_sub55, clouds_sub70, clouds_sub51, clouds_sub82), clouds_gradw5(clouds_perm0(clouds_perm72 + clouds_sellt81), clouds_sub67, clouds_sub70, clouds_sub51, clouds_sub82)));
    float clouds_lerp84 = clouds_lerp2(clouds_fade54, clouds_lerp2(clouds_fade56, clouds_gradw5(clouds_perm0(clouds_perm74 + clouds_sellt81), clouds_sub55, clouds_sub53, clouds_sub75, clouds_sub82), clouds_gradw5(clouds_perm0(clouds_perm76 + clouds_sellt81), clouds_sub67, clouds_sub53, clouds_sub75, clouds_sub82)), clouds_lerp2(clouds_fade56, clouds_gradw5(clouds_perm0(clouds_perm77 + clouds_sellt81), clouds_sub55, clouds_sub70, clouds_sub75, clouds_sub82), clouds_gradw5(clouds_perm0(clouds_perm78 + clouds_sellt81), clouds_sub67, clouds_sub70, clouds_sub75, clouds_sub82)));
    return 0.64 * clouds_lerp2(clouds_fade1(clouds_sub50), clouds_lerp2(clouds_fade52, clouds_lerp73, clouds_lerp79), clouds_lerp2(clouds_fade52, clouds_lerp83, clouds_lerp84));
}

float clouds_value(
    point clouds_P,
    float ntime)
{
    point clouds_vadd89 = clouds_P * 2.0 + point(0.3, 0.1, 0.37);
    float clouds_mul90 = 3.0 * ntime;
    point clouds_vscale91 = clouds_vadd89 * 2.0;
    point clouds_vscale92 = clouds_vadd89 * 4.0;
    float clouds_add93 = clouds_snoisew6(clouds_vadd89[0], clouds_vadd89[1], clouds_vadd89[2], clouds_mul90, 0.0, 3.0, 0.0) + 0.5 * clouds_snoisew6(clouds_vscale91[0], clouds_vscale91[1], clouds_vscale91[2], clouds_mul90 * 2.0, 1.0, 3.0, 1.0) + 0.25 * clouds_snoisew6(clouds_vscale92[0], clouds_vscale92[1], clouds_vscale92[2], clouds_mul90 * 4.0, 2.0, 3.0, 2.0);
    point clouds_vscale94 = clouds_vadd89 * 8.0;
    point clouds_vscale95 = clouds_vadd89 * 16.0;
    point clouds_vscale96 = clouds_vadd89 * 32.0;
    float clouds_add97 = clouds_add93 + 0.125 * clouds_snoisew6(clouds_vscale94[0], clouds_vscale94[1], clouds_vscale94[2], clouds_mul90 * 8.0, 3.0, 3.0, 0.0) + 0.0625 * clouds_snoisew6(clouds_vscale95[0], clouds_vscale95[1], clouds_vscale95[2], clouds_mul90 * 16.0, 4.0, 3.0, 1.0) + 0.03125 * clouds_snoisew6(clouds_vscale96[0], clouds_vscale96[1], clouds_vscale96[2], clouds_mul90 * 32.0, 5.0, 3.0, 2.0);
    point clouds_vscale98 = clouds_vadd89 * 64.0;
    float clouds_v86 = smoothstep(0.45, 0.95, 0.5 + 0.8 * (clouds_add97 + 0.015625 * clouds_snoisew6(clouds_vscale98[0], clouds_vscale98[1], clouds_vscale98[2], clouds_mul90 * 64.0, 6.0, 3.0, 0.0)));
    return clouds_v86;
}

color clouds_color(
    point clouds_P,
    float ntime)
{
    point clouds_vadd100 = clouds_P * 2.0 + point(0.3, 0.1, 0.37);
    float clouds_mul101 = 3.0 * ntime;
    point clouds_vscale102 = clouds_vadd100 * 2.0;
    point clouds_vscale103 = clouds_vadd100 * 4.0;
    float clouds_add104 = clouds_snoisew6(clouds_vadd100[0], clouds_vadd100[1], clouds_vadd100[2], clouds_mul101, 0.0, 3.0, 0.0) + 0.5 * clouds_snoisew6(clouds_vscale102[0], clouds_vscale102[1], clouds_vscale102[2], clouds_mul101 * 2.0, 1.0, 3.0, 1.0) + 0.25 * clouds_snoisew6(clouds_vscale103[0], clouds_vscale103[1], clouds_vscale103[2], clouds_mul101 * 4.0, 2.0, 3.0, 2.0);
    point clouds_vscale105 = clouds_vadd100 * 8.0;
    point clouds_vscale106 = clouds_vadd100 * 16.0;
    point clouds_vscale107 = clouds_vadd100 * 32.0;
    float clouds_add108 = clouds_add104 + 0.125 * clouds_snoisew6(clouds_vscale105[0], clouds_vscale105[1], clouds_vscale105[2], clouds_mul101 * 8.0, 3.0, 3.0, 0.0) + 0.0625 * clouds_snoisew6(clouds_vscale106[0], clouds_vscale106[1], clouds_vscale106[2], clouds_mul101 * 16.0, 4.0, 3.0, 1.0) + 0.03125 * clouds_snoisew6(clouds_vscale107[0], clouds_vscale107[1], clouds_vscale107[2], clouds_mul101 * 32.0, 5.0, 3.0, 2.0);
    point clouds_vscale109 = clouds_vadd100 * 64.0;
    float clouds_mul110 = 3.0 * min(max(smoothstep(0.45, 0.95, 0.5 + 0.8 * (clouds_add108 + 0.015625 * clouds_snoisew6(clouds_vscale109[0], clouds_vscale109[1], clouds_vscale109[2], clouds_mul101 * 64.0, 6.0, 3.0, 0.0))), 0.0), 1.0);
    float clouds_min111 = min(floor(clouds_mul110), 2.0);
    point clouds_vsellt112 = clouds_min111 < 1.0 ? point(0.2, 0.4, 0.85) : (clouds_min111 < 2.0 ? point(0.5, 0.65, 0.9) : point(0.95, 0.95, 0.97));
    point clouds_rgb87 = (clouds_vsellt112 * (-1.0) + (clouds_min111 < 1.0 ? point(0.5, 0.65, 0.9) : (clouds_min111 < 2.0 ? point(0.95, 0.95, 0.97) : point(1.0, 1.0, 1.0)))) * (clouds_mul110 - clouds_min111) + clouds_vsellt112;
    color clouds_c88 = color(clouds_rgb87[0], clouds_rgb87[1], clouds_rgb87[2]);
    return clouds_c88;
}

