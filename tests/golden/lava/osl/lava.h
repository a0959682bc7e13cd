/* texanim OSL include lava (exact mode: the reference noise): generated, do not edit.
 * #include it in a shader, then call
 *   float lava_value(point P, float ntime, ...)  the texture value
 *   color lava_color(point P, float ntime, ...)  its linear colour
 * with ntime the normalised time in [0,1] and P in the texture's space
 * (e.g. transform("object", P)); the exposed parameters follow ntime. Every
 * name starts with lava_. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
float lava_perm0(float lava_v7)
{
    float lava_imod8 = lava_v7 - 289.0 * floor((lava_v7 + 0.5) / 289.0);
    float lava_mul9 = (34.0 * lava_imod8 + 10.0) * lava_imod8;
    return lava_mul9 - 289.0 * floor((lava_mul9 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
float lava_fade1(float lava_t11)
{
    return lava_t11 * lava_t11 * lava_t11 * (lava_t11 * (lava_t11 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
float lava_lerp2(float lava_t13, float lava_a14, float lava_b15)
{
    return lava_a14 + lava_t13 * (lava_b15 - lava_a14);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
float lava_cell3(float lava_v17, float lava_sm18)
{
    float lava_add19 = floor(lava_v17) + lava_sm18;
    float lava_sub20 = lava_add19 - 289.0 * floor(lava_add19 * 0.0034602076124567475);
    float lava_sellt21 = lava_sub20 < 0.0 ? lava_sub20 + 289.0 : lava_sub20;
    return lava_sellt21 < 288.5 ? lava_sellt21 : lava_sellt21 - 289.0;
}

/* the w cell of v mod the period wp plus sw = seed mod wp */
float lava_cellw4(float lava_v23, float lava_sw24, float lava_wp25)
{
    float lava_add26 = floor(lava_v23) + lava_sw24;
    float lava_sub27 = lava_add26 - lava_wp25 * floor(lava_add26 * (1.0 / lava_wp25));
    float lava_sellt28 = lava_sub27 < 0.0 ? lava_sub27 + lava_wp25 : lava_sub27;
    return lava_sellt28 < lava_wp25 - 0.5 ? lava_sellt28 : lava_sellt28 - lava_wp25;
}

/* the 4-D gradient h mod 32 (zero on axis h mod 32 / 8, signs from bits 0, 1, 2) dotted with (x, y, z, w) */
float lava_gradw5(float lava_h30, float lava_x31, float lava_y32, float lava_z33, float lava_w34)
{
    float lava_imod35 = lava_h30 - 32.0 * floor((lava_h30 + 0.5) / 32.0);
    float lava_floor36 = floor(lava_imod35 * 0.125);
    float lava_sub37 = lava_imod35 - 8.0 * lava_floor36;
    float lava_sellt38 = lava_floor36 < 0.5 ? lava_y32 : lava_x31;
    float lava_floor39 = floor(lava_sub37 * 0.5);
    float lava_sellt40 = lava_floor36 < 1.5 ? lava_z33 : lava_y32;
    float lava_sellt41 = lava_floor36 < 2.5 ? lava_w34 : lava_z33;
    return (lava_sub37 - 2.0 * floor((lava_sub37 + 0.5) / 2.0) < 0.5 ? lava_sellt38 : -lava_sellt38) + (lava_floor39 - 2.0 * floor((lava_floor39 + 0.5) / 2.0) < 0.5 ? lava_sellt40 : -lava_sellt40) + (floor(lava_sub37 * 0.25) < 0.5 ? lava_sellt41 : -lava_sellt41);
}

/* signed 4-D reference noise 0.64 n in [-1,1], periodic in w with the integer period wp; sm the seed mod 289, sw the seed mod wp */
float lava_snoisew6(float lava_x43, float lava_y44, float lava_z45, float lava_w46, float lava_sm47, float lava_wp48, float lava_sw49)
{
    float lava_sub50 = lava_w46 - floor(lava_w46);
    float lava_sub51 = lava_z45 - floor(lava_z45);
    float lava_fade52 = lava_fade1(lava_sub51);
    float lava_sub53 = lava_y44 - floor(lava_y44);
    float lava_fade54 = lava_fade1(lava_sub53);
    float lava_sub55 = lava_x43 - floor(lava_x43);
    float lava_fade56 = lava_fade1(lava_sub55);
    float lava_cell57 = lava_cell3(lava_x43, lava_sm47);
    float lava_cell58 = lava_cell3(lava_y44, lava_sm47);
    float lava_add59 = lava_perm0(lava_cell57) + lava_cell58;
    float lava_cell60 = lava_cell3(lava_z45, lava_sm47);
    float lava_add61 = lava_perm0(lava_add59) + lava_cell60;
    float lava_perm62 = lava_perm0(lava_add61);
    float lava_cellw63 = lava_cellw4(lava_w46, lava_sw49, lava_wp48);
    float lava_add64 = lava_perm0(lava_cell57 + 1.0) + lava_cell58;
    float lava_add65 = lava_perm0(lava_add64) + lava_cell60;
    float lava_perm66 = lava_perm0(lava_add65);
    float lava_sub67 = lava_sub55 - 1.0;
    float lava_add68 = lava_perm0(lava_add59 + 1.0) + lava_cell60;
    float lava_perm69 = lava_perm0(lava_add68);
    float lava_sub70 = lava_sub53 - 1.0;
    float lava_add71 = lava_perm0(lava_add64 + 1.0) + lava_cell60;
    float lava_perm72 = lava_perm0(lava_add71);
    float lava_lerp73 = lava_lerp2(lava_fade54, lava_lerp2(lava_fade56, lava_gradw5(lava_perm0(lava_perm62 + lava_cellw63), lava_sub55, lava_sub53, lava_sub51, lava_sub50), lava_gradw5(lava_perm0(lava_perm66 + lava_cellw63), lava_sub67, lava_sub53, lava_sub51, lava_sub50)), lava_lerp2(lava_fade56, lava_gradw5(lava_perm0(lava_perm69 + lava_cellw63), lava_sub55, lava_sub70, lava_sub51, lava_sub50), lava_gradw5(lava_perm0(lava_perm72 + lava_cellw63), lava_sub67, lava_sub70, lava_sub51, lava_sub50)));
    float lava_perm74 = lava_perm0(lava_add61 + 1.0);
    float lava_sub75 = lava_sub51 - 1.0;
    float lava_perm76 = lava_perm0(lava_add65 + 1.0);
    float lava_perm77 = lava_perm0(lava_add68 + 1.0);
    float lava_perm78 = lava_perm0(lava_add71 + 1.0);
    float lava_lerp79 = lava_lerp2(lava_fade54, lava_lerp2(lava_fade56, lava_gradw5(lava_perm0(lava_perm74 + lava_cellw63), lava_sub55, lava_sub53, lava_sub75, lava_sub50), lava_gradw5(lava_perm0(lava_perm76 + lava_cellw63), lava_sub67, lava_sub53, lava_sub75, lava_sub50)), lava_lerp2(lava_fade56, lava_gradw5(lava_perm0(lava_perm77 + lava_cellw63), lava_sub55, lava_sub70, lava_sub75, lava_sub50), lava_gradw5(lava_perm0(lava_perm78 + lava_cellw63), lava_sub67, lava_sub70, lava_sub75, lava_sub50)));
    float lava_add80 = lava_cellw63 + 1.0;
    float lava_sellt81 = lava_add80 < lava_wp48 - 0.5 ? lava_add80 : 0.0;
    float lava_sub82 = lava_sub50 - 1.0;
    float lava_lerp83 = lava_lerp2(lava_fade54, lava_lerp2(lava_fade56, lava_gradw5(lava_perm0(lava_perm62 + lava_sellt81), lava_sub55, lava_sub53, lava_sub51, lava_sub82), lava_gradw5(lava_perm0(lava_perm66 + lava_sellt81), lava_sub67, lava_sub53, lava_sub51, lava_sub82)), lava_lerp2(lava_fade56, lava_gradw5(lava_perm0(lava_perm69 + lava_sellt81), lava_sub55, lava_sub70, lava_sub51, lava_sub82), lava_gradw5(lava_perm0(lava_perm72 + lava_sellt81), lava_sub67, lava_sub70, lava_sub51, lava_sub82)));
    float lava_lerp84 = lava_lerp2(lava_fade54, lava_lerp2(lava_fade56, lava_gradw5(lava_perm0(lava_perm74 + lava_sellt81), lava_sub55, lava_sub53, lava_sub75, lava_sub82), lava_gradw5(lava_perm0(lava_perm76 + lava_sellt81), lava_sub67, lava_sub53, lava_sub75, lava_sub82)), lava_lerp2(lava_fade56, lava_gradw5(lava_perm0(lava_perm77 + lava_sellt81), lava_sub55, lava_sub70, lava_sub75, lava_sub82), lava_gradw5(lava_perm0(lava_perm78 + lava_sellt81), lava_sub67, lava_sub70, lava_sub75, lava_sub82)));
    return 0.64 * lava_lerp2(lava_fade1(lava_sub50), lava_lerp2(lava_fade52, lava_lerp73, lava_lerp79), lava_lerp2(lava_fade52, lava_lerp83, lava_lerp84));
}

float lava_value(
    point lava_P,
    float ntime)
{
    point lava_vadd89 = lava_P + point(1.0, 0.2, 0.0) * (0.4 * ntime);
    point lava_vscale90 = lava_vadd89 * 1.2;
    float lava_vx91 = lava_vscale90[0];
    float lava_vy92 = lava_vscale90[1];
    float lava_vz93 = lava_vscale90[2];
    point lava_vec94 = point(2.0 * (0.5 + 0.5 * lava_snoisew6(lava_vx91, lava_vy92, lava_vz93, ntime, 0.0, 289.0, 0.0)) - 1.0, 2.0 * (0.5 + 0.5 * lava_snoisew6(lava_vx91, lava_vy92, lava_vz93, ntime, 101.0, 289.0, 101.0)) - 1.0, 2.0 * (0.5 + 0.5 * lava_snoisew6(lava_vx91, lava_vy92, lava_vz93, ntime, 203.0, 289.0, 203.0)) - 1.0);
    point lava_vadd95 = (lava_vadd89 + lava_vec94 * 0.15) * 2.0 + point(0.0, 0.0, 0.37);
    float lava_mul96 = 1.5 * ntime;
    point lava_vscale97 = lava_vadd95 * 2.0;
    point lava_vscale98 = lava_vadd95 * 4.0;
    float lava_add99 = abs(lava_snoisew6(lava_vadd95[0], lava_vadd95[1], lava_vadd95[2], lava_mul96, 0.0, 289.0, 0.0)) + 0.5 * abs(lava_snoisew6(lava_vscale97[0], lava_vscale97[1], lava_vscale97[2], lava_mul96 * 2.0, 1.0, 289.0, 1.0)) + 0.25 * abs(lava_snoisew6(lava_vscale98[0], lava_vscale98[1], lava_vscale98[2], lava_mul96 * 4.0, 2.0, 289.0, 2.0));
    point lava_vscale100 = lava_vadd95 * 8.0;
    point lava_vscale101 = lava_vadd95 * 16.0;
    float lava_add102 = lava_add99 + 0.125 * abs(lava_snoisew6(lava_vscale100[0], lava_vscale100[1], lava_vscale100[2], lava_mul96 * 8.0, 3.0, 289.0, 3.0)) + 0.0625 * abs(lava_snoisew6(lava_vscale101[0], lava_vscale101[1], lava_vscale101[2], lava_mul96 * 16.0, 4.0, 289.0, 4.0));
    float lava_v86 = 2.2 * lava_add102;
    return lava_v86;
}

color lava_color(
    point lava_P,
    float ntime)
{
    point lava_vadd104 = lava_P + point(1.0, 0.2, 0.0) * (0.4 * ntime);
    point lava_vscale105 = lava_vadd104 * 1.2;
    float lava_vx106 = lava_vscale105[0];
    float lava_vy107 = lava_vscale105[1];
    float lava_vz108 = lava_vscale105[2];
    point lava_vec109 = point(2.0 * (0.5 + 0.5 * lava_snoisew6(lava_vx106, lava_vy107, lava_vz108, ntime, 0.0, 289.0, 0.0)) - 1.0, 2.0 * (0.5 + 0.5 * lava_snoisew6(lava_vx106, lava_vy107, lava_vz108, ntime, 101.0, 289.0, 101.0)) - 1.0, 2.0 * (0.5 + 0.5 * lava_snoisew6(lava_vx106, lava_vy107, lava_vz108, ntime, 203.0, 289.0, 203.0)) - 1.0);
    point lava_vadd110 = (lava_vadd104 + lava_vec109 * 0.15) * 2.0 + point(0.0, 0.0, 0.37);
    float lava_mul111 = 1.5 * ntime;
    point lava_vscale112 = lava_vadd110 * 2.0;
    point lava_vscale113 = lava_vadd110 * 4.0;
    float lava_add114 = abs(lava_snoisew6(lava_vadd110[0], lava_vadd110[1], lava_vadd110[2], lava_mul111, 0.0, 289.0, 0.0)) + 0.5 * abs(lava_snoisew6(lava_vscale112[0], lava_vscale112[1], lava_vscale112[2], lava_mul111 * 2.0, 1.0, 289.0, 1.0)) + 0.25 * abs(lava_snoisew6(lava_vscale113[0], lava_vscale113[1], lava_vscale113[2], lava_mul111 * 4.0, 2.0, 289.0, 2.0));
    point lava_vscale115 = lava_vadd110 * 8.0;
    point lava_vscale116 = lava_vadd110 * 16.0;
    float lava_add117 = lava_add114 + 0.125 * abs(lava_snoisew6(lava_vscale115[0], lava_vscale115[1], lava_vscale115[2], lava_mul111 * 8.0, 3.0, 289.0, 3.0)) + 0.0625 * abs(lava_snoisew6(lava_vscale116[0], lava_vscale116[1], lava_vscale116[2], lava_mul111 * 16.0, 4.0, 289.0, 4.0));
    float lava_mul118 = 4.0 * min(max(2.2 * lava_add117, 0.0), 1.0);
    float lava_min119 = min(floor(lava_mul118), 3.0);
    point lava_vsellt120 = lava_min119 < 2.0 ? point(1.0, 0.95, 0.5) : (lava_min119 < 3.0 ? point(1.0, 0.55, 0.05) : point(0.75, 0.12, 0.0));
    point lava_vscale121 = lava_vsellt120 * (-0.5);
    point lava_vsellt122 = lava_min119 < 2.0 ? (lava_min119 < 1.0 ? point(1.0, 0.95, 0.5) : point(1.0, 0.55, 0.05)) : (lava_min119 < 3.0 ? point(0.75, 0.12, 0.0) : point(0.25, 0.02, 0.0));
    point lava_vsellt123 = lava_min119 < 2.0 ? (lava_min119 < 1.0 ? point(1.0, 0.55, 0.05) : point(0.75, 0.12, 0.0)) : (lava_min119 < 3.0 ? point(0.25, 0.02, 0.0) : point(0.05, 0.02, 0.02));
    point lava_vsellt124 = lava_min119 < 2.0 ? (lava_min119 < 1.0 ? point(0.75, 0.12, 0.0) : point(0.25, 0.02, 0.0)) : point(0.05, 0.02, 0.02);
    float lava_sub125 = lava_mul118 - lava_min119;
    point lava_vscale126 = ((lava_vscale121 + lava_vsellt122 * 1.5 + lava_vsellt123 * (-1.5) + lava_vsellt124 * 0.5) * lava_sub125 + (lava_vsellt120 + lava_vsellt122 * (-2.5) + lava_vsellt123 * 2.0 + lava_vsellt124 * (-0.5))) * lava_sub125;
    point lava_rgb87 = (lava_vscale126 + (lava_vscale121 + lava_vsellt123 * 0.5)) * lava_sub125 + lava_vsellt122;
    color lava_c88 = color(lava_rgb87[0], lava_rgb87[1], lava_rgb87[2]);
    return lava_c88;
}

