/* texanim displacement shader (exact mode: the reference noise): generated, do not edit.
 * ntime is the normalised time in [0,1]; IR vectors are points. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
float clouds_perm0(float clouds_v7)
{
    float clouds_imod8 = clouds_v7 - 289 * floor((clouds_v7 + 0.5) / 289);
    float clouds_mul9 = (34 * clouds_imod8 + 10) * clouds_imod8;
    return clouds_mul9 - 289 * floor((clouds_mul9 + 0.5) / 289);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
float clouds_fade1(float clouds_t11)
{
    return clouds_t11 * clouds_t11 * clouds_t11 * (clouds_t11 * (clouds_t11 * 6 - 15) + 10);
}

/* a + t (b - a) */
float clouds_lerp2(float clouds_t13; float clouds_a14; float clouds_b15)
{
    return clouds_a14 + clouds_t13 * (clouds_b15 - clouds_a14);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
float clouds_cell3(float clouds_v17; float clouds_sm18)
{
    float clouds_add19 = floor(clouds_v17) + clouds_sm18;
    float clouds_sub20 = clouds_add19 - 289 * floor(clouds_add19 * 0.0034602076124567475);
    float clouds_sellt21 = clouds_sub20 < 0 ? clouds_sub20 + 289 : clouds_sub20;
    return clouds_sellt21 < 288.5 ? clouds_sellt21 : clouds_sellt21 - 289;
}

/* the w cell of v mod the period wp plus sw = seed mod wp */
float clouds_cellw4(float clouds_v23; float clouds_sw24; float clouds_wp25)
{
    float clouds_add26 = floor(clouds_v23) + clouds_sw24;
    float clouds_sub27 = clouds_add26 - clouds_wp25 * floor(clouds_add26 * (1 / clouds_wp25));
    float clouds_sellt28 = clouds_sub27 < 0 ? clouds_sub27 + clouds_wp25 : clouds_sub27;
    return clouds_sellt28 < clouds_wp25 - 0.5 ? clouds_sellt28 : clouds_sellt28 - clouds_wp25;
}

/* the 4-D gradient h mod 32 (zero on axis h mod 32 / 8, signs from bits 0, 1, 2) dotted with (x, y, z, w) */
float clouds_gradw5(float clouds_h30; float clouds_x31; float clouds_y32; float clouds_z33; float clouds_w34)
{
    float clouds_imod35 = clouds_h30 - 32 * floor((clouds_h30 + 0.5) / 32);
    float clouds_floor36 = floor(clouds_imod35 * 0.125);
    float clouds_sub37 = clouds_imod35 - 8 * clouds_floor36;
    float clouds_sellt38 = clouds_floor36 < 0.5 ? clouds_y32 : clouds_x31;
    float clouds_floor39 = floor(clouds_sub37 * 0.5);
    float clouds_sellt40 = clouds_floor36 < 1.5 ? clouds_z33 : clouds_y32;
    float clouds_sellt41 = clouds_floor36 < 2.5 ? clouds_w34 : clouds_z33;
    return (clouds_sub37 - 2 * floor((clouds_sub37 + 0.5) / 2) < 0.5 ? clouds_sellt38 : -clouds_sellt38) + (clouds_floor39 - 2 * floor((clouds_floor39 + 0.5) / 2) < 0.5 ? clouds_sellt40 : -clouds_sellt40) + (floor(clouds_sub37 * 0.25) < 0.5 ? clouds_sellt41 : -clouds_sellt41);
}

/* signed 4-D reference noise 0.64 n in [-1,1], periodic in w with the integer period wp; sm the seed mod 289, sw the seed mod wp */
float clouds_snoisew6(float clouds_x43; float clouds_y44; float clouds_z45; float clouds_w46; float clouds_sm47; float clouds_wp48; float clouds_sw49)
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
    float clouds_add64 = clouds_perm0(clouds_cell57 + 1) + clouds_cell58;
    float clouds_add65 = clouds_perm0(clouds_add64) + clouds_cell60;
    float clouds_perm66 = clouds_perm0(clouds_add65);
    float clouds_sub67 = clouds_sub55 - 1;
    float clouds_add68 = clouds_perm0(clouds_add59 + 1) + clouds_cell60;
    float clouds_perm69 = clouds_perm0(clouds_add68);
    float clouds_sub70 = clouds_sub53 - 1;
    float clouds_add71 = clouds_perm0(clouds_add64 + 1) + clouds_cell60;
    float clouds_perm72 = clouds_perm0(clouds_add71);
    float clouds_lerp73 = clouds_lerp2(clouds_fade54, clouds_lerp2(clouds_fade56, clouds_gradw5(clouds_perm0(clouds_perm62 + clouds_cellw63), clouds_sub55, clouds_sub53, clouds_sub51, clouds_sub50), clouds_gradw5(clouds_perm0(clouds_perm66 + clouds_cellw63), clouds_sub67, clouds_sub53, clouds_sub51, clouds_sub50)), clouds_lerp2(clouds_fade56, clouds_gradw5(clouds_perm0(clouds_perm69 + clouds_cellw63), clouds_sub55, clouds_sub70, clouds_sub51, clouds_sub50), clouds_gradw5(clouds_perm0(clouds_perm72 + clouds_cellw63), clouds_sub67, clouds_sub70, clouds_sub51, clouds_sub50)));
    float clouds_perm74 = clouds_perm0(clouds_add61 + 1);
    float clouds_sub75 = clouds_sub51 - 1;
    float clouds_perm76 = clouds_perm0(clouds_add65 + 1);
    float clouds_perm77 = clouds_perm0(clouds_add68 + 1);
    float clouds_perm78 = clouds_perm0(clouds_add71 + 1);
    float clouds_lerp79 = clouds_lerp2(clouds_fade54, clouds_lerp2(clouds_fade56, clouds_gradw5(clouds_perm0(clouds_perm74 + clouds_cellw63), clouds_sub55, clouds_sub53, clouds_sub75, clouds_sub50), clouds_gradw5(clouds_perm0(clouds_perm76 + clouds_cellw63), clouds_sub67, clouds_sub53, clouds_sub75, clouds_sub50)), clouds_lerp2(clouds_fade56, clouds_gradw5(clouds_perm0(clouds_perm77 + clouds_cellw63), clouds_sub55, clouds_sub70, clouds_sub75, clouds_sub50), clouds_gradw5(clouds_perm0(clouds_perm78 + clouds_cellw63), clouds_sub67, clouds_sub70, clouds_sub75, clouds_sub50)));
    float clouds_add80 = clouds_cellw63 + 1;
    float clouds_sellt81 = clouds_add80 < clouds_wp48 - 0.5 ? clouds_add80 : 0;
    float clouds_sub82 = clouds_sub50 - 1;
    float clouds_lerp83 = clouds_lerp2(clouds_fade54, clouds_lerp2(clouds_fade56, clouds_gradw5(clouds_perm0(clouds_perm62 + clouds_sellt81), clouds_sub55, clouds_sub53, clouds_sub51, clouds_sub82), clouds_gradw5(clouds_perm0(clouds_perm66 + clouds_sellt81), clouds_sub67, clouds_sub53, clouds_sub51, clouds_sub82)), clouds_lerp2(clouds_fade56, clouds_gradw5(clouds_perm0(clouds_perm69 + clouds_sellt81), clouds_sub55, clouds_sub70, clouds_sub51, clouds_sub82), clouds_gradw5(clouds_perm0(clouds_perm72 + clouds_sellt81), clouds_sub67, clouds_sub70, clouds_sub51, clouds_sub82)));
    float clouds_lerp84 = clouds_lerp2(clouds_fade54, clouds_lerp2(clouds_fade56, clouds_gradw5(clouds_perm0(clouds_perm74 + clouds_sellt81), clouds_sub55, clouds_sub53, clouds_sub75, clouds_sub82), clouds_gradw5(clouds_perm0(clouds_perm76 + clouds_sellt81), clouds_sub67, clouds_sub53, clouds_sub75, clouds_sub82)), clouds_lerp2(clouds_fade56, clouds_gradw5(clouds_perm0(clouds_perm77 + clouds_sellt81), clouds_sub55, clouds_sub70, clouds_sub75, clouds_sub82), clouds_gradw5(clouds_perm0(clouds_perm78 + clouds_sellt81), clouds_sub67, clouds_sub70, clouds_sub75, clouds_sub82)));
    return 0.64 * clouds_lerp2(clouds_fade1(clouds_sub50), clouds_lerp2(clouds_fade52, clouds_lerp73, clouds_lerp79), clouds_lerp2(clouds_fade52, clouds_lerp83, clouds_lerp84));
}

displacement clouds_displace(
    float ntime = 0;
    float Km = 0.1)
{
    point clouds_P = transform("shader", P);
    point clouds_vadd86 = clouds_P * 2 + point(0.3, 0.1, 0.37);
    uniform float clouds_mul87 = 3 * ntime;
    point clouds_vscale88 = clouds_vadd86 * 2;
    point clouds_vscale89 = clouds_vadd86 * 4;
    float clouds_add90 = clouds_snoisew6(xcomp(clouds_vadd86), ycomp(clouds_vadd86), zcomp(clouds_vadd86), clouds_mul87, 0, 3, 0) + 0.5 * clouds_snoisew6(xcomp(clouds_vscale88), ycomp(clouds_vscale88), zcomp(clouds_vscale88), clouds_mul87 * 2, 1, 3, 1) + 0.25 * clouds_snoisew6(xcomp(clouds_vscale89), ycomp(clouds_vscale89), zcomp(clouds_vscale89), clouds_mul87 * 4, 2, 3, 2);
    point clouds_vscale91 = clouds_vadd86 * 8;
    point clouds_vscale92 = clouds_vadd86 * 16;
    point clouds_vscale93 = clouds_vadd86 * 32;
    float clouds_add94 = clouds_add90 + 0.125 * clouds_snoisew6(xcomp(clouds_vscale91), ycomp(clouds_vscale91), zcomp(clouds_vscale91), clouds_mul87 * 8, 3, 3, 0) + 0.0625 * clouds_snoisew6(xcomp(clouds_vscale92), ycomp(clouds_vscale92), zcomp(clouds_vscale92), clouds_mul87 * 16, 4, 3, 1) + 0.03125 * clouds_snoisew6(xcomp(clouds_vscale93), ycomp(clouds_vscale93), zcomp(clouds_vscale93), clouds_mul87 * 32, 5, 3, 2);
    point clouds_vscale95 = clouds_vadd86 * 64;
    float clouds_value = smoothstep(0.45, 0.95, 0.5 + 0.8 * (clouds_add94 + 0.015625 * clouds_snoisew6(xcomp(clouds_vscale95), ycomp(clouds_vscale95), zcomp(clouds_vscale95), clouds_mul87 * 64, 6, 3, 0)));
    P = P + Km * (clouds_value - 0.5) * normalize(N);
    N = calculatenormal(P);
}
