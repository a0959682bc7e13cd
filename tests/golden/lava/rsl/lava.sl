/* texanim surface shader (exact mode: the reference noise): generated, do not edit.
 * ntime is the normalised time in [0,1]; IR vectors are points. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
float lava_perm0(float lava_v7)
{
    float lava_imod8 = lava_v7 - 289 * floor((lava_v7 + 0.5) / 289);
    float lava_mul9 = (34 * lava_imod8 + 10) * lava_imod8;
    return lava_mul9 - 289 * floor((lava_mul9 + 0.5) / 289);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
float lava_fade1(float lava_t11)
{
    return lava_t11 * lava_t11 * lava_t11 * (lava_t11 * (lava_t11 * 6 - 15) + 10);
}

/* a + t (b - a) */
float lava_lerp2(float lava_t13; float lava_a14; float lava_b15)
{
    return lava_a14 + lava_t13 * (lava_b15 - lava_a14);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
float lava_cell3(float lava_v17; float lava_sm18)
{
    float lava_add19 = floor(lava_v17) + lava_sm18;
    float lava_sub20 = lava_add19 - 289 * floor(lava_add19 * 0.0034602076124567475);
    float lava_sellt21 = lava_sub20 < 0 ? lava_sub20 + 289 : lava_sub20;
    return lava_sellt21 < 288.5 ? lava_sellt21 : lava_sellt21 - 289;
}

/* the w cell of v mod the period wp plus sw = seed mod wp */
float lava_cellw4(float lava_v23; float lava_sw24; float lava_wp25)
{
    float lava_add26 = floor(lava_v23) + lava_sw24;
    float lava_sub27 = lava_add26 - lava_wp25 * floor(lava_add26 * (1 / lava_wp25));
    float lava_sellt28 = lava_sub27 < 0 ? lava_sub27 + lava_wp25 : lava_sub27;
    return lava_sellt28 < lava_wp25 - 0.5 ? lava_sellt28 : lava_sellt28 - lava_wp25;
}

/* the 4-D gradient h mod 32 (zero on axis h mod 32 / 8, signs from bits 0, 1, 2) dotted with (x, y, z, w) */
float lava_gradw5(float lava_h30; float lava_x31; float lava_y32; float lava_z33; float lava_w34)
{
    float lava_imod35 = lava_h30 - 32 * floor((lava_h30 + 0.5) / 32);
    float lava_floor36 = floor(lava_imod35 * 0.125);
    float lava_sub37 = lava_imod35 - 8 * lava_floor36;
    float lava_sellt38 = lava_floor36 < 0.5 ? lava_y32 : lava_x31;
    float lava_floor39 = floor(lava_sub37 * 0.5);
    float lava_sellt40 = lava_floor36 < 1.5 ? lava_z33 : lava_y32;
    float lava_sellt41 = lava_floor36 < 2.5 ? lava_w34 : lava_z33;
    return (lava_sub37 - 2 * floor((lava_sub37 + 0.5) / 2) < 0.5 ? lava_sellt38 : -lava_sellt38) + (lava_floor39 - 2 * floor((lava_floor39 + 0.5) / 2) < 0.5 ? lava_sellt40 : -lava_sellt40) + (floor(lava_sub37 * 0.25) < 0.5 ? lava_sellt41 : -lava_sellt41);
}

/* signed 4-D reference noise 0.64 n in [-1,1], periodic in w with the integer period wp; sm the seed mod 289, sw the seed mod wp */
float lava_snoisew6(float lava_x43; float lava_y44; float lava_z45; float lava_w46; float lava_sm47; float lava_wp48; float lava_sw49)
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
    float lava_add64 = lava_perm0(lava_cell57 + 1) + lava_cell58;
    float lava_add65 = lava_perm0(lava_add64) + lava_cell60;
    float lava_perm66 = lava_perm0(lava_add65);
    float lava_sub67 = lava_sub55 - 1;
    float lava_add68 = lava_perm0(lava_add59 + 1) + lava_cell60;
    float lava_perm69 = lava_perm0(lava_add68);
    float lava_sub70 = lava_sub53 - 1;
    float lava_add71 = lava_perm0(lava_add64 + 1) + lava_cell60;
    float lava_perm72 = lava_perm0(lava_add71);
    float lava_lerp73 = lava_lerp2(lava_fade54, lava_lerp2(lava_fade56, lava_gradw5(lava_perm0(lava_perm62 + lava_cellw63), lava_sub55, lava_sub53, lava_sub51, lava_sub50), lava_gradw5(lava_perm0(lava_perm66 + lava_cellw63), lava_sub67, lava_sub53, lava_sub51, lava_sub50)), lava_lerp2(lava_fade56, lava_gradw5(lava_perm0(lava_perm69 + lava_cellw63), lava_sub55, lava_sub70, lava_sub51, lava_sub50), lava_gradw5(lava_perm0(lava_perm72 + lava_cellw63), lava_sub67, lava_sub70, lava_sub51, lava_sub50)));
    float lava_perm74 = lava_perm0(lava_add61 + 1);
    float lava_sub75 = lava_sub51 - 1;
    float lava_perm76 = lava_perm0(lava_add65 + 1);
    float lava_perm77 = lava_perm0(lava_add68 + 1);
    float lava_perm78 = lava_perm0(lava_add71 + 1);
    float lava_lerp79 = lava_lerp2(lava_fade54, lava_lerp2(lava_fade56, lava_gradw5(lava_perm0(lava_perm74 + lava_cellw63), lava_sub55, lava_sub53, lava_sub75, lava_sub50), lava_gradw5(lava_perm0(lava_perm76 + lava_cellw63), lava_sub67, lava_sub53, lava_sub75, lava_sub50)), lava_lerp2(lava_fade56, lava_gradw5(lava_perm0(lava_perm77 + lava_cellw63), lava_sub55, lava_sub70, lava_sub75, lava_sub50), lava_gradw5(lava_perm0(lava_perm78 + lava_cellw63), lava_sub67, lava_sub70, lava_sub75, lava_sub50)));
    float lava_add80 = lava_cellw63 + 1;
    float lava_sellt81 = lava_add80 < lava_wp48 - 0.5 ? lava_add80 : 0;
    float lava_sub82 = lava_sub50 - 1;
    float lava_lerp83 = lava_lerp2(lava_fade54, lava_lerp2(lava_fade56, lava_gradw5(lava_perm0(lava_perm62 + lava_sellt81), lava_sub55, lava_sub53, lava_sub51, lava_sub82), lava_gradw5(lava_perm0(lava_perm66 + lava_sellt81), lava_sub67, lava_sub53, lava_sub51, lava_sub82)), lava_lerp2(lava_fade56, lava_gradw5(lava_perm0(lava_perm69 + lava_sellt81), lava_sub55, lava_sub70, lava_sub51, lava_sub82), lava_gradw5(lava_perm0(lava_perm72 + lava_sellt81), lava_sub67, lava_sub70, lava_sub51, lava_sub82)));
    float lava_lerp84 = lava_lerp2(lava_fade54, lava_lerp2(lava_fade56, lava_gradw5(lava_perm0(lava_perm74 + lava_sellt81), lava_sub55, lava_sub53, lava_sub75, lava_sub82), lava_gradw5(lava_perm0(lava_perm76 + lava_sellt81), lava_sub67, lava_sub53, lava_sub75, lava_sub82)), lava_lerp2(lava_fade56, lava_gradw5(lava_perm0(lava_perm77 + lava_sellt81), lava_sub55, lava_sub70, lava_sub75, lava_sub82), lava_gradw5(lava_perm0(lava_perm78 + lava_sellt81), lava_sub67, lava_sub70, lava_sub75, lava_sub82)));
    return 0.64 * lava_lerp2(lava_fade1(lava_sub50), lava_lerp2(lava_fade52, lava_lerp73, lava_lerp79), lava_lerp2(lava_fade52, lava_lerp83, lava_lerp84));
}

surface lava_surface(
    float ntime = 0)
{
    point lava_P = transform("shader", P);
    point lava_vadd86 = lava_P + point(1, 0.2, 0) * (0.4 * ntime);
    point lava_vscale87 = lava_vadd86 * 1.2;
    float lava_vx88 = xcomp(lava_vscale87);
    float lava_vy89 = ycomp(lava_vscale87);
    float lava_vz90 = zcomp(lava_vscale87);
    point lava_vec91 = point(2 * (0.5 + 0.5 * lava_snoisew6(lava_vx88, lava_vy89, lava_vz90, ntime, 0, 289, 0)) - 1, 2 * (0.5 + 0.5 * lava_snoisew6(lava_vx88, lava_vy89, lava_vz90, ntime, 101, 289, 101)) - 1, 2 * (0.5 + 0.5 * lava_snoisew6(lava_vx88, lava_vy89, lava_vz90, ntime, 203, 289, 203)) - 1);
    point lava_vadd92 = (lava_vadd86 + lava_vec91 * 0.15) * 2 + point(0, 0, 0.37);
    uniform float lava_mul93 = 1.5 * ntime;
    point lava_vscale94 = lava_vadd92 * 2;
    point lava_vscale95 = lava_vadd92 * 4;
    float lava_add96 = abs(lava_snoisew6(xcomp(lava_vadd92), ycomp(lava_vadd92), zcomp(lava_vadd92), lava_mul93, 0, 289, 0)) + 0.5 * abs(lava_snoisew6(xcomp(lava_vscale94), ycomp(lava_vscale94), zcomp(lava_vscale94), lava_mul93 * 2, 1, 289, 1)) + 0.25 * abs(lava_snoisew6(xcomp(lava_vscale95), ycomp(lava_vscale95), zcomp(lava_vscale95), lava_mul93 * 4, 2, 289, 2));
    point lava_vscale97 = lava_vadd92 * 8;
    point lava_vscale98 = lava_vadd92 * 16;
    float lava_add99 = lava_add96 + 0.125 * abs(lava_snoisew6(xcomp(lava_vscale97), ycomp(lava_vscale97), zcomp(lava_vscale97), lava_mul93 * 8, 3, 289, 3)) + 0.0625 * abs(lava_snoisew6(xcomp(lava_vscale98), ycomp(lava_vscale98), zcomp(lava_vscale98), lava_mul93 * 16, 4, 289, 4));
    float lava_mul100 = 4 * min(max(2.2 * lava_add99, 0), 1);
    float lava_min101 = min(floor(lava_mul100), 3);
    point lava_vsellt102 = lava_min101 < 3 ? point(1, 0.55, 0.05) : point(0.75, 0.12, 0);
    point lava_vsellt103 = lava_min101 < 2 ? point(1, 0.95, 0.5) : lava_vsellt102;
    point lava_vscale104 = lava_vsellt103 * (-0.5);
    point lava_vsellt105 = lava_min101 < 1 ? point(1, 0.95, 0.5) : point(1, 0.55, 0.05);
    point lava_vsellt106 = lava_min101 < 3 ? point(0.75, 0.12, 0) : point(0.25, 0.02, 0);
    point lava_vsellt107 = lava_min101 < 2 ? lava_vsellt105 : lava_vsellt106;
    point lava_vsellt108 = lava_min101 < 1 ? point(1, 0.55, 0.05) : point(0.75, 0.12, 0);
    point lava_vsellt109 = lava_min101 < 3 ? point(0.25, 0.02, 0) : point(0.05, 0.02, 0.02);
    point lava_vsellt110 = lava_min101 < 2 ? lava_vsellt108 : lava_vsellt109;
    point lava_vsellt111 = lava_min101 < 1 ? point(0.75, 0.12, 0) : point(0.25, 0.02, 0);
    point lava_vsellt112 = lava_min101 < 2 ? lava_vsellt111 : point(0.05, 0.02, 0.02);
    float lava_sub113 = lava_mul100 - lava_min101;
    point lava_vscale114 = ((lava_vscale104 + lava_vsellt107 * 1.5 + lava_vsellt110 * (-1.5) + lava_vsellt112 * 0.5) * lava_sub113 + (lava_vsellt103 + lava_vsellt107 * (-2.5) + lava_vsellt110 * 2 + lava_vsellt112 * (-0.5))) * lava_sub113;
    point lava_rgb = (lava_vscale114 + (lava_vscale104 + lava_vsellt110 * 0.5)) * lava_sub113 + lava_vsellt107;
    color lava_color = color(xcomp(lava_rgb), ycomp(lava_rgb), zcomp(lava_rgb));
    Oi = Os;
    Ci = Os * lava_color;
}
