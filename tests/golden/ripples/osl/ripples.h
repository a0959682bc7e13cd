/* texanim OSL include ta (exact mode: the reference noise): generated, do not edit.
 * #include it in a shader, then call
 *   float ta_value(point P, float ntime, ...)  the texture value
 *   color ta_color(point P, float ntime, ...)  its linear colour
 * with ntime the normalised time in [0,1] and P in the texture's space
 * (e.g. transform("object", P)); the exposed parameters follow ntime. Every
 * name starts with ta_. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
float ta_perm0(float ta_v7)
{
    float ta_imod8 = ta_v7 - 289.0 * floor((ta_v7 + 0.5) / 289.0);
    float ta_mul9 = (34.0 * ta_imod8 + 10.0) * ta_imod8;
    return ta_mul9 - 289.0 * floor((ta_mul9 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
float ta_fade1(float ta_t11)
{
    return ta_t11 * ta_t11 * ta_t11 * (ta_t11 * (ta_t11 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
float ta_lerp2(float ta_t13, float ta_a14, float ta_b15)
{
    return ta_a14 + ta_t13 * (ta_b15 - ta_a14);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
float ta_cell3(float ta_v17, float ta_sm18)
{
    float ta_add19 = floor(ta_v17) + ta_sm18;
    float ta_sub20 = ta_add19 - 289.0 * floor(ta_add19 * 0.0034602076124567475);
    float ta_sellt21 = ta_sub20 < 0.0 ? ta_sub20 + 289.0 : ta_sub20;
    return ta_sellt21 < 288.5 ? ta_sellt21 : ta_sellt21 - 289.0;
}

/* the w cell of v mod the period wp plus sw = seed mod wp */
float ta_cellw4(float ta_v23, float ta_sw24, float ta_wp25)
{
    float ta_add26 = floor(ta_v23) + ta_sw24;
    float ta_sub27 = ta_add26 - ta_wp25 * floor(ta_add26 * (1.0 / ta_wp25));
    float ta_sellt28 = ta_sub27 < 0.0 ? ta_sub27 + ta_wp25 : ta_sub27;
    return ta_sellt28 < ta_wp25 - 0.5 ? ta_sellt28 : ta_sellt28 - ta_wp25;
}

/* the 4-D gradient h mod 32 (zero on axis h mod 32 / 8, signs from bits 0, 1, 2) dotted with (x, y, z, w) */
float ta_gradw5(float ta_h30, float ta_x31, float ta_y32, float ta_z33, float ta_w34)
{
    float ta_imod35 = ta_h30 - 32.0 * floor((ta_h30 + 0.5) / 32.0);
    float ta_floor36 = floor(ta_imod35 * 0.125);
    float ta_sub37 = ta_imod35 - 8.0 * ta_floor36;
    float ta_sellt38 = ta_floor36 < 0.5 ? ta_y32 : ta_x31;
    float ta_floor39 = floor(ta_sub37 * 0.5);
    float ta_sellt40 = ta_floor36 < 1.5 ? ta_z33 : ta_y32;
    float ta_sellt41 = ta_floor36 < 2.5 ? ta_w34 : ta_z33;
    return (ta_sub37 - 2.0 * floor((ta_sub37 + 0.5) / 2.0) < 0.5 ? ta_sellt38 : -ta_sellt38) + (ta_floor39 - 2.0 * floor((ta_floor39 + 0.5) / 2.0) < 0.5 ? ta_sellt40 : -ta_sellt40) + (floor(ta_sub37 * 0.25) < 0.5 ? ta_sellt41 : -ta_sellt41);
}

/* signed 4-D reference noise 0.64 n in [-1,1], periodic in w with the integer period wp; sm the seed mod 289, sw the seed mod wp */
float ta_snoisew6(float ta_x43, float ta_y44, float ta_z45, float ta_w46, float ta_sm47, float ta_wp48, float ta_sw49)
{
    float ta_sub50 = ta_w46 - floor(ta_w46);
    float ta_sub51 = ta_z45 - floor(ta_z45);
    float ta_fade52 = ta_fade1(ta_sub51);
    float ta_sub53 = ta_y44 - floor(ta_y44);
    float ta_fade54 = ta_fade1(ta_sub53);
    float ta_sub55 = ta_x43 - floor(ta_x43);
    float ta_fade56 = ta_fade1(ta_sub55);
    float ta_cell57 = ta_cell3(ta_x43, ta_sm47);
    float ta_cell58 = ta_cell3(ta_y44, ta_sm47);
    float ta_add59 = ta_perm0(ta_cell57) + ta_cell58;
    float ta_cell60 = ta_cell3(ta_z45, ta_sm47);
    float ta_add61 = ta_perm0(ta_add59) + ta_cell60;
    float ta_perm62 = ta_perm0(ta_add61);
    float ta_cellw63 = ta_cellw4(ta_w46, ta_sw49, ta_wp48);
    float ta_add64 = ta_perm0(ta_cell57 + 1.0) + ta_cell58;
    float ta_add65 = ta_perm0(ta_add64) + ta_cell60;
    float ta_perm66 = ta_perm0(ta_add65);
    float ta_sub67 = ta_sub55 - 1.0;
    float ta_add68 = ta_perm0(ta_add59 + 1.0) + ta_cell60;
    float ta_perm69 = ta_perm0(ta_add68);
    float ta_sub70 = ta_sub53 - 1.0;
    float ta_add71 = ta_perm0(ta_add64 + 1.0) + ta_cell60;
    float ta_perm72 = ta_perm0(ta_add71);
    float ta_lerp73 = ta_lerp2(ta_fade54, ta_lerp2(ta_fade56, ta_gradw5(ta_perm0(ta_perm62 + ta_cellw63), ta_sub55, ta_sub53, ta_sub51, ta_sub50), ta_gradw5(ta_perm0(ta_perm66 + ta_cellw63), ta_sub67, ta_sub53, ta_sub51, ta_sub50)), ta_lerp2(ta_fade56, ta_gradw5(ta_perm0(ta_perm69 + ta_cellw63), ta_sub55, ta_sub70, ta_sub51, ta_sub50), ta_gradw5(ta_perm0(ta_perm72 + ta_cellw63), ta_sub67, ta_sub70, ta_sub51, ta_sub50)));
    float ta_perm74 = ta_perm0(ta_add61 + 1.0);
    float ta_sub75 = ta_sub51 - 1.0;
    float ta_perm76 = ta_perm0(ta_add65 + 1.0);
    float ta_perm77 = ta_perm0(ta_add68 + 1.0);
    float ta_perm78 = ta_perm0(ta_add71 + 1.0);
    float ta_lerp79 = ta_lerp2(ta_fade54, ta_lerp2(ta_fade56, ta_gradw5(ta_perm0(ta_perm74 + ta_cellw63), ta_sub55, ta_sub53, ta_sub75, ta_sub50), ta_gradw5(ta_perm0(ta_perm76 + ta_cellw63), ta_sub67, ta_sub53, ta_sub75, ta_sub50)), ta_lerp2(ta_fade56, ta_gradw5(ta_perm0(ta_perm77 + ta_cellw63), ta_sub55, ta_sub70, ta_sub75, ta_sub50), ta_gradw5(ta_perm0(ta_perm78 + ta_cellw63), ta_sub67, ta_sub70, ta_sub75, ta_sub50)));
    float ta_add80 = ta_cellw63 + 1.0;
    float ta_sellt81 = ta_add80 < ta_wp48 - 0.5 ? ta_add80 : 0.0;
    float ta_sub82 = ta_sub50 - 1.0;
    float ta_lerp83 = ta_lerp2(ta_fade54, ta_lerp2(ta_fade56, ta_gradw5(ta_perm0(ta_perm62 + ta_sellt81), ta_sub55, ta_sub53, ta_sub51, ta_sub82), ta_gradw5(ta_perm0(ta_perm66 + ta_sellt81), ta_sub67, ta_sub53, ta_sub51, ta_sub82)), ta_lerp2(ta_fade56, ta_gradw5(ta_perm0(ta_perm69 + ta_sellt81), ta_sub55, ta_sub70, ta_sub51, ta_sub82), ta_gradw5(ta_perm0(ta_perm72 + ta_sellt81), ta_sub67, ta_sub70, ta_sub51, ta_sub82)));
    float ta_lerp84 = ta_lerp2(ta_fade54, ta_lerp2(ta_fade56, ta_gradw5(ta_perm0(ta_perm74 + ta_sellt81), ta_sub55, ta_sub53, ta_sub75, ta_sub82), ta_gradw5(ta_perm0(ta_perm76 + ta_sellt81), ta_sub67, ta_sub53, ta_sub75, ta_sub82)), ta_lerp2(ta_fade56, ta_gradw5(ta_perm0(ta_perm77 + ta_sellt81), ta_sub55, ta_sub70, ta_sub75, ta_sub82), ta_gradw5(ta_perm0(ta_perm78 + ta_sellt81), ta_sub67, ta_sub70, ta_sub75, ta_sub82)));
    return 0.64 * ta_lerp2(ta_fade1(ta_sub50), ta_lerp2(ta_fade52, ta_lerp73, ta_lerp79), ta_lerp2(ta_fade52, ta_lerp83, ta_lerp84));
}

float ta_value(
    point ta_P,
    float ntime)
{
    point ta_vscale89 = ta_P * 1.5;
    float ta_vx90 = ta_vscale89[0];
    float ta_vy91 = ta_vscale89[1];
    float ta_vz92 = ta_vscale89[2];
    float ta_mul93 = 2.0 * ntime;
    point ta_vec94 = point(2.0 * (0.5 + 0.5 * ta_snoisew6(ta_vx90, ta_vy91, ta_vz92, ta_mul93, 0.0, 2.0, 0.0)) - 1.0, 2.0 * (0.5 + 0.5 * ta_snoisew6(ta_vx90, ta_vy91, ta_vz92, ta_mul93, 101.0, 2.0, 1.0)) - 1.0, 2.0 * (0.5 + 0.5 * ta_snoisew6(ta_vx90, ta_vy91, ta_vz92, ta_mul93, 203.0, 2.0, 1.0)) - 1.0);
    point ta_vadd95 = (ta_P + ta_vec94 * 0.08) * 3.0 + point(0.0, 0.0, 0.37);
    float ta_mul96 = 3.0 * ntime;
    point ta_vscale97 = ta_vadd95 * 2.0;
    float ta_div98 = 1.3 * (abs(ta_snoisew6(ta_vadd95[0], ta_vadd95[1], ta_vadd95[2], ta_mul96, 0.0, 3.0, 0.0)) + 0.5 * abs(ta_snoisew6(ta_vscale97[0], ta_vscale97[1], ta_vscale97[2], ta_mul96 * 2.0, 1.0, 3.0, 1.0))) / 0.6;
    float ta_v86 = pow(min(max(min(max(ta_div98, 0.0), 1.0), 0.0), 1.0), 0.35);
    return ta_v86;
}

color ta_color(
    point ta_P,
    float ntime)
{
    point ta_vscale100 = ta_P * 1.5;
    float ta_vx101 = ta_vscale100[0];
    float ta_vy102 = ta_vscale100[1];
    float ta_vz103 = ta_vscale100[2];
    float ta_mul104 = 2.0 * ntime;
    point ta_vec105 = point(2.0 * (0.5 + 0.5 * ta_snoisew6(ta_vx101, ta_vy102, ta_vz103, ta_mul104, 0.0, 2.0, 0.0)) - 1.0, 2.0 * (0.5 + 0.5 * ta_snoisew6(ta_vx101, ta_vy102, ta_vz103, ta_mul104, 101.0, 2.0, 1.0)) - 1.0, 2.0 * (0.5 + 0.5 * ta_snoisew6(ta_vx101, ta_vy102, ta_vz103, ta_mul104, 203.0, 2.0, 1.0)) - 1.0);
    point ta_vadd106 = (ta_P + ta_vec105 * 0.08) * 3.0 + point(0.0, 0.0, 0.37);
    float ta_mul107 = 3.0 * ntime;
    point ta_vscale108 = ta_vadd106 * 2.0;
    float ta_div109 = 1.3 * (abs(ta_snoisew6(ta_vadd106[0], ta_vadd106[1], ta_vadd106[2], ta_mul107, 0.0, 3.0, 0.0)) + 0.5 * abs(ta_snoisew6(ta_vscale108[0], ta_vscale108[1], ta_vscale108[2], ta_mul107 * 2.0, 1.0, 3.0, 1.0))) / 0.6;
    float ta_mul110 = 2.0 * min(max(pow(min(max(min(max(ta_div109, 0.0), 1.0), 0.0), 1.0), 0.35), 0.0), 1.0);
    float ta_min111 = min(floor(ta_mul110), 1.0);
    point ta_vsellt112 = ta_min111 < 1.0 ? point(0.9, 1.0, 1.0) : point(0.3, 0.7, 0.85);
    point ta_vsellt113 = ta_min111 < 1.0 ? point(0.3, 0.7, 0.85) : point(0.02, 0.25, 0.45);
    float ta_sub114 = ta_mul110 - ta_min111;
    point ta_vadd115 = ((point((-0.45), (-0.5), (-0.5)) + ta_vsellt112 * 1.5 + ta_vsellt113 * (-1.5) + point(0.01, 0.125, 0.225)) * ta_sub114 + (point(0.9, 1.0, 1.0) + ta_vsellt112 * (-2.5) + ta_vsellt113 * 2.0 + point((-0.01), (-0.125), (-0.225)))) * ta_sub114 + (point((-0.45), (-0.5), (-0.5)) + ta_vsellt113 * 0.5);
    point ta_rgb87 = ta_vadd115 * ta_sub114 + ta_vsellt112;
    color ta_c88 = color(ta_rgb87[0], ta_rgb87[1], ta_rgb87[2]);
    return ta_c88;
}

