/* texanim displacement shader (exact mode: the reference noise): generated, do not edit.
 * ntime is the normalised time in [0,1]; IR vectors are points. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
float ta_perm0(float ta_v7)
{
    float ta_imod8 = ta_v7 - 289 * floor((ta_v7 + 0.5) / 289);
    float ta_mul9 = (34 * ta_imod8 + 10) * ta_imod8;
    return ta_mul9 - 289 * floor((ta_mul9 + 0.5) / 289);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
float ta_fade1(float ta_t11)
{
    return ta_t11 * ta_t11 * ta_t11 * (ta_t11 * (ta_t11 * 6 - 15) + 10);
}

/* a + t (b - a) */
float ta_lerp2(float ta_t13; float ta_a14; float ta_b15)
{
    return ta_a14 + ta_t13 * (ta_b15 - ta_a14);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
float ta_cell3(float ta_v17; float ta_sm18)
{
    float ta_add19 = floor(ta_v17) + ta_sm18;
    float ta_sub20 = ta_add19 - 289 * floor(ta_add19 * 0.0034602076124567475);
    float ta_sellt21 = ta_sub20 < 0 ? ta_sub20 + 289 : ta_sub20;
    return ta_sellt21 < 288.5 ? ta_sellt21 : ta_sellt21 - 289;
}

/* the w cell of v mod the period wp plus sw = seed mod wp */
float ta_cellw4(float ta_v23; float ta_sw24; float ta_wp25)
{
    float ta_add26 = floor(ta_v23) + ta_sw24;
    float ta_sub27 = ta_add26 - ta_wp25 * floor(ta_add26 * (1 / ta_wp25));
    float ta_sellt28 = ta_sub27 < 0 ? ta_sub27 + ta_wp25 : ta_sub27;
    return ta_sellt28 < ta_wp25 - 0.5 ? ta_sellt28 : ta_sellt28 - ta_wp25;
}

/* the 4-D gradient h mod 32 (zero on axis h mod 32 / 8, signs from bits 0, 1, 2) dotted with (x, y, z, w) */
float ta_gradw5(float ta_h30; float ta_x31; float ta_y32; float ta_z33; float ta_w34)
{
    float ta_imod35 = ta_h30 - 32 * floor((ta_h30 + 0.5) / 32);
    float ta_floor36 = floor(ta_imod35 * 0.125);
    float ta_sub37 = ta_imod35 - 8 * ta_floor36;
    float ta_sellt38 = ta_floor36 < 0.5 ? ta_y32 : ta_x31;
    float ta_floor39 = floor(ta_sub37 * 0.5);
    float ta_sellt40 = ta_floor36 < 1.5 ? ta_z33 : ta_y32;
    float ta_sellt41 = ta_floor36 < 2.5 ? ta_w34 : ta_z33;
    return (ta_sub37 - 2 * floor((ta_sub37 + 0.5) / 2) < 0.5 ? ta_sellt38 : -ta_sellt38) + (ta_floor39 - 2 * floor((ta_floor39 + 0.5) / 2) < 0.5 ? ta_sellt40 : -ta_sellt40) + (floor(ta_sub37 * 0.25) < 0.5 ? ta_sellt41 : -ta_sellt41);
}

/* signed 4-D reference noise 0.64 n in [-1,1], periodic in w with the integer period wp; sm the seed mod 289, sw the seed mod wp */
float ta_snoisew6(float ta_x43; float ta_y44; float ta_z45; float ta_w46; float ta_sm47; float ta_wp48; float ta_sw49)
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
    float ta_add64 = ta_perm0(ta_cell57 + 1) + ta_cell58;
    float ta_add65 = ta_perm0(ta_add64) + ta_cell60;
    float ta_perm66 = ta_perm0(ta_add65);
    float ta_sub67 = ta_sub55 - 1;
    float ta_add68 = ta_perm0(ta_add59 + 1) + ta_cell60;
    float ta_perm69 = ta_perm0(ta_add68);
    float ta_sub70 = ta_sub53 - 1;
    float ta_add71 = ta_perm0(ta_add64 + 1) + ta_cell60;
    float ta_perm72 = ta_perm0(ta_add71);
    float ta_lerp73 = ta_lerp2(ta_fade54, ta_lerp2(ta_fade56, ta_gradw5(ta_perm0(ta_perm62 + ta_cellw63), ta_sub55, ta_sub53, ta_sub51, ta_sub50), ta_gradw5(ta_perm0(ta_perm66 + ta_cellw63), ta_sub67, ta_sub53, ta_sub51, ta_sub50)), ta_lerp2(ta_fade56, ta_gradw5(ta_perm0(ta_perm69 + ta_cellw63), ta_sub55, ta_sub70, ta_sub51, ta_sub50), ta_gradw5(ta_perm0(ta_perm72 + ta_cellw63), ta_sub67, ta_sub70, ta_sub51, ta_sub50)));
    float ta_perm74 = ta_perm0(ta_add61 + 1);
    float ta_sub75 = ta_sub51 - 1;
    float ta_perm76 = ta_perm0(ta_add65 + 1);
    float ta_perm77 = ta_perm0(ta_add68 + 1);
    float ta_perm78 = ta_perm0(ta_add71 + 1);
    float ta_lerp79 = ta_lerp2(ta_fade54, ta_lerp2(ta_fade56, ta_gradw5(ta_perm0(ta_perm74 + ta_cellw63), ta_sub55, ta_sub53, ta_sub75, ta_sub50), ta_gradw5(ta_perm0(ta_perm76 + ta_cellw63), ta_sub67, ta_sub53, ta_sub75, ta_sub50)), ta_lerp2(ta_fade56, ta_gradw5(ta_perm0(ta_perm77 + ta_cellw63), ta_sub55, ta_sub70, ta_sub75, ta_sub50), ta_gradw5(ta_perm0(ta_perm78 + ta_cellw63), ta_sub67, ta_sub70, ta_sub75, ta_sub50)));
    float ta_add80 = ta_cellw63 + 1;
    float ta_sellt81 = ta_add80 < ta_wp48 - 0.5 ? ta_add80 : 0;
    float ta_sub82 = ta_sub50 - 1;
    float ta_lerp83 = ta_lerp2(ta_fade54, ta_lerp2(ta_fade56, ta_gradw5(ta_perm0(ta_perm62 + ta_sellt81), ta_sub55, ta_sub53, ta_sub51, ta_sub82), ta_gradw5(ta_perm0(ta_perm66 + ta_sellt81), ta_sub67, ta_sub53, ta_sub51, ta_sub82)), ta_lerp2(ta_fade56, ta_gradw5(ta_perm0(ta_perm69 + ta_sellt81), ta_sub55, ta_sub70, ta_sub51, ta_sub82), ta_gradw5(ta_perm0(ta_perm72 + ta_sellt81), ta_sub67, ta_sub70, ta_sub51, ta_sub82)));
    float ta_lerp84 = ta_lerp2(ta_fade54, ta_lerp2(ta_fade56, ta_gradw5(ta_perm0(ta_perm74 + ta_sellt81), ta_sub55, ta_sub53, ta_sub75, ta_sub82), ta_gradw5(ta_perm0(ta_perm76 + ta_sellt81), ta_sub67, ta_sub53, ta_sub75, ta_sub82)), ta_lerp2(ta_fade56, ta_gradw5(ta_perm0(ta_perm77 + ta_sellt81), ta_sub55, ta_sub70, ta_sub75, ta_sub82), ta_gradw5(ta_perm0(ta_perm78 + ta_sellt81), ta_sub67, ta_sub70, ta_sub75, ta_sub82)));
    return 0.64 * ta_lerp2(ta_fade1(ta_sub50), ta_lerp2(ta_fade52, ta_lerp73, ta_lerp79), ta_lerp2(ta_fade52, ta_lerp83, ta_lerp84));
}

displacement ta_displace(
    float ntime = 0;
    float Km = 0.1)
{
    point ta_P = transform("shader", P);
    point ta_vadd86 = ta_P + point(1, 0.2, 0) * (0.4 * ntime);
    point ta_vscale87 = ta_vadd86 * 1.2;
    float ta_vx88 = xcomp(ta_vscale87);
    float ta_vy89 = ycomp(ta_vscale87);
    float ta_vz90 = zcomp(ta_vscale87);
    point ta_vec91 = point(2 * (0.5 + 0.5 * ta_snoisew6(ta_vx88, ta_vy89, ta_vz90, ntime, 0, 289, 0)) - 1, 2 * (0.5 + 0.5 * ta_snoisew6(ta_vx88, ta_vy89, ta_vz90, ntime, 101, 289, 101)) - 1, 2 * (0.5 + 0.5 * ta_snoisew6(ta_vx88, ta_vy89, ta_vz90, ntime, 203, 289, 203)) - 1);
    point ta_vadd92 = (ta_vadd86 + ta_vec91 * 0.15) * 2 + point(0, 0, 0.37);
    uniform float ta_mul93 = 1.5 * ntime;
    point ta_vscale94 = ta_vadd92 * 2;
    point ta_vscale95 = ta_vadd92 * 4;
    float ta_add96 = abs(ta_snoisew6(xcomp(ta_vadd92), ycomp(ta_vadd92), zcomp(ta_vadd92), ta_mul93, 0, 289, 0)) + 0.5 * abs(ta_snoisew6(xcomp(ta_vscale94), ycomp(ta_vscale94), zcomp(ta_vscale94), ta_mul93 * 2, 1, 289, 1)) + 0.25 * abs(ta_snoisew6(xcomp(ta_vscale95), ycomp(ta_vscale95), zcomp(ta_vscale95), ta_mul93 * 4, 2, 289, 2));
    point ta_vscale97 = ta_vadd92 * 8;
    point ta_vscale98 = ta_vadd92 * 16;
    float ta_add99 = ta_add96 + 0.125 * abs(ta_snoisew6(xcomp(ta_vscale97), ycomp(ta_vscale97), zcomp(ta_vscale97), ta_mul93 * 8, 3, 289, 3)) + 0.0625 * abs(ta_snoisew6(xcomp(ta_vscale98), ycomp(ta_vscale98), zcomp(ta_vscale98), ta_mul93 * 16, 4, 289, 4));
    float ta_value = 2.2 * ta_add99;
    P = P + Km * (ta_value - 0.5) * normalize(N);
    N = calculatenormal(P);
}
