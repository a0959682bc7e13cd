/* texanim surface shader (exact mode: the reference noise): generated, do not edit.
 * ntime is the normalised time in [0,1]; IR vectors are points. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
float ripples_t_perm0(float ripples_t_v7)
{
    float ripples_t_imod8 = ripples_t_v7 - 289 * floor((ripples_t_v7 + 0.5) / 289);
    float ripples_t_mul9 = (34 * ripples_t_imod8 + 10) * ripples_t_imod8;
    return ripples_t_mul9 - 289 * floor((ripples_t_mul9 + 0.5) / 289);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
float ripples_t_fade1(float ripples_t_t11)
{
    return ripples_t_t11 * ripples_t_t11 * ripples_t_t11 * (ripples_t_t11 * (ripples_t_t11 * 6 - 15) + 10);
}

/* a + t (b - a) */
float ripples_t_lerp2(float ripples_t_t13; float ripples_t_a14; float ripples_t_b15)
{
    return ripples_t_a14 + ripples_t_t13 * (ripples_t_b15 - ripples_t_a14);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
float ripples_t_cell3(float ripples_t_v17; float ripples_t_sm18)
{
    float ripples_t_add19 = floor(ripples_t_v17) + ripples_t_sm18;
    float ripples_t_sub20 = ripples_t_add19 - 289 * floor(ripples_t_add19 * 0.0034602076124567475);
    float ripples_t_sellt21 = ripples_t_sub20 < 0 ? ripples_t_sub20 + 289 : ripples_t_sub20;
    return ripples_t_sellt21 < 288.5 ? ripples_t_sellt21 : ripples_t_sellt21 - 289;
}

/* the w cell of v mod the period wp plus sw = seed mod wp */
float ripples_t_cellw4(float ripples_t_v23; float ripples_t_sw24; float ripples_t_wp25)
{
    float ripples_t_add26 = floor(ripples_t_v23) + ripples_t_sw24;
    float ripples_t_sub27 = ripples_t_add26 - ripples_t_wp25 * floor(ripples_t_add26 * (1 / ripples_t_wp25));
    float ripples_t_sellt28 = ripples_t_sub27 < 0 ? ripples_t_sub27 + ripples_t_wp25 : ripples_t_sub27;
    return ripples_t_sellt28 < ripples_t_wp25 - 0.5 ? ripples_t_sellt28 : ripples_t_sellt28 - ripples_t_wp25;
}

/* the 4-D gradient h mod 32 (zero on axis h mod 32 / 8, signs from bits 0, 1, 2) dotted with (x, y, z, w) */
float ripples_t_gradw5(float ripples_t_h30; float ripples_t_x31; float ripples_t_y32; float ripples_t_z33; float ripples_t_w34)
{
    float ripples_t_imod35 = ripples_t_h30 - 32 * floor((ripples_t_h30 + 0.5) / 32);
    float ripples_t_floor36 = floor(ripples_t_imod35 * 0.125);
    float ripples_t_sub37 = ripples_t_imod35 - 8 * ripples_t_floor36;
    float ripples_t_sellt38 = ripples_t_floor36 < 0.5 ? ripples_t_y32 : ripples_t_x31;
    float ripples_t_floor39 = floor(ripples_t_sub37 * 0.5);
    float ripples_t_sellt40 = ripples_t_floor36 < 1.5 ? ripples_t_z33 : ripples_t_y32;
    float ripples_t_sellt41 = ripples_t_floor36 < 2.5 ? ripples_t_w34 : ripples_t_z33;
    return (ripples_t_sub37 - 2 * floor((ripples_t_sub37 + 0.5) / 2) < 0.5 ? ripples_t_sellt38 : -ripples_t_sellt38) + (ripples_t_floor39 - 2 * floor((ripples_t_floor39 + 0.5) / 2) < 0.5 ? ripples_t_sellt40 : -ripples_t_sellt40) + (floor(ripples_t_sub37 * 0.25) < 0.5 ? ripples_t_sellt41 : -ripples_t_sellt41);
}

/* signed 4-D reference noise 0.64 n in [-1,1], periodic in w with the integer period wp; sm the seed mod 289, sw the seed mod wp */
float ripples_t_snoisew6(float ripples_t_x43; float ripples_t_y44; float ripples_t_z45; float ripples_t_w46; float ripples_t_sm47; float ripples_t_wp48; float ripples_t_sw49)
{
    float ripples_t_sub50 = ripples_t_w46 - floor(ripples_t_w46);
    float ripples_t_sub51 = ripples_t_z45 - floor(ripples_t_z45);
    float ripples_t_fade52 = ripples_t_fade1(ripples_t_sub51);
    float ripples_t_sub53 = ripples_t_y44 - floor(ripples_t_y44);
    float ripples_t_fade54 = ripples_t_fade1(ripples_t_sub53);
    float ripples_t_sub55 = ripples_t_x43 - floor(ripples_t_x43);
    float ripples_t_fade56 = ripples_t_fade1(ripples_t_sub55);
    float ripples_t_cell57 = ripples_t_cell3(ripples_t_x43, ripples_t_sm47);
    float ripples_t_cell58 = ripples_t_cell3(ripples_t_y44, ripples_t_sm47);
    float ripples_t_add59 = ripples_t_perm0(ripples_t_cell57) + ripples_t_cell58;
    float ripples_t_cell60 = ripples_t_cell3(ripples_t_z45, ripples_t_sm47);
    float ripples_t_add61 = ripples_t_perm0(ripples_t_add59) + ripples_t_cell60;
    float ripples_t_perm62 = ripples_t_perm0(ripples_t_add61);
    float ripples_t_cellw63 = ripples_t_cellw4(ripples_t_w46, ripples_t_sw49, ripples_t_wp48);
    float ripples_t_add64 = ripples_t_perm0(ripples_t_cell57 + 1) + ripples_t_cell58;
    float ripples_t_add65 = ripples_t_perm0(ripples_t_add64) + ripples_t_cell60;
    float ripples_t_perm66 = ripples_t_perm0(ripples_t_add65);
    float ripples_t_sub67 = ripples_t_sub55 - 1;
    float ripples_t_add68 = ripples_t_perm0(ripples_t_add59 + 1) + ripples_t_cell60;
    float ripples_t_perm69 = ripples_t_perm0(ripples_t_add68);
    float ripples_t_sub70 = ripples_t_sub53 - 1;
    float ripples_t_add71 = ripples_t_perm0(ripples_t_add64 + 1) + ripples_t_cell60;
    float ripples_t_perm72 = ripples_t_perm0(ripples_t_add71);
    float ripples_t_lerp73 = ripples_t_lerp2(ripples_t_fade54, ripples_t_lerp2(ripples_t_fade56, ripples_t_gradw5(ripples_t_perm0(ripples_t_perm62 + ripples_t_cellw63), ripples_t_sub55, ripples_t_sub53, ripples_t_sub51, ripples_t_sub50), ripples_t_gradw5(ripples_t_perm0(ripples_t_perm66 + ripples_t_cellw63), ripples_t_sub67, ripples_t_sub53, ripples_t_sub51, ripples_t_sub50)), ripples_t_lerp2(ripples_t_fade56, ripples_t_gradw5(ripples_t_perm0(ripples_t_perm69 + ripples_t_cellw63), ripples_t_sub55, ripples_t_sub70, ripples_t_sub51, ripples_t_sub50), ripples_t_gradw5(ripples_t_perm0(ripples_t_perm72 + ripples_t_cellw63), ripples_t_sub67, ripples_t_sub70, ripples_t_sub51, ripples_t_sub50)));
    float ripples_t_perm74 = ripples_t_perm0(ripples_t_add61 + 1);
    float ripples_t_sub75 = ripples_t_sub51 - 1;
    float ripples_t_perm76 = ripples_t_perm0(ripples_t_add65 + 1);
    float ripples_t_perm77 = ripples_t_perm0(ripples_t_add68 + 1);
    float ripples_t_perm78 = ripples_t_perm0(ripples_t_add71 + 1);
    float ripples_t_lerp79 = ripples_t_lerp2(ripples_t_fade54, ripples_t_lerp2(ripples_t_fade56, ripples_t_gradw5(ripples_t_perm0(ripples_t_perm74 + ripples_t_cellw63), ripples_t_sub55, ripples_t_sub53, ripples_t_sub75, ripples_t_sub50), ripples_t_gradw5(ripples_t_perm0(ripples_t_perm76 + ripples_t_cellw63), ripples_t_sub67, ripples_t_sub53, ripples_t_sub75, ripples_t_sub50)), ripples_t_lerp2(ripples_t_fade56, ripples_t_gradw5(ripples_t_perm0(ripples_t_perm77 + ripples_t_cellw63), ripples_t_sub55, ripples_t_sub70, ripples_t_sub75, ripples_t_sub50), ripples_t_gradw5(ripples_t_perm0(ripples_t_perm78 + ripples_t_cellw63), ripples_t_sub67, ripples_t_sub70, ripples_t_sub75, ripples_t_sub50)));
    float ripples_t_add80 = ripples_t_cellw63 + 1;
    float ripples_t_sellt81 = ripples_t_add80 < ripples_t_wp48 - 0.5 ? ripples_t_add80 : 0;
    float ripples_t_sub82 = ripples_t_sub50 - 1;
    float ripples_t_lerp83 = ripples_t_lerp2(ripples_t_fade54, ripples_t_lerp2(ripples_t_fade56, ripples_t_gradw5(ripples_t_perm0(ripples_t_perm62 + ripples_t_sellt81), ripples_t_sub55, ripples_t_sub53, ripples_t_sub51, ripples_t_sub82), ripples_t_gradw5(ripples_t_perm0(ripples_t_perm66 + ripples_t_sellt81), ripples_t_sub67, ripples_t_sub53, ripples_t_sub51, ripples_t_sub82)), ripples_t_lerp2(ripples_t_fade56, ripples_t_gradw5(ripples_t_perm0(ripples_t_perm69 + ripples_t_sellt81), ripples_t_sub55, ripples_t_sub70, ripples_t_sub51, ripples_t_sub82), ripples_t_gradw5(ripples_t_perm0(ripples_t_perm72 + ripples_t_sellt81), ripples_t_sub67, ripples_t_sub70, ripples_t_sub51, ripples_t_sub82)));
    float ripples_t_lerp84 = ripples_t_lerp2(ripples_t_fade54, ripples_t_lerp2(ripples_t_fade56, ripples_t_gradw5(ripples_t_perm0(ripples_t_perm74 + ripples_t_sellt81), ripples_t_sub55, ripples_t_sub53, ripples_t_sub75, ripples_t_sub82), ripples_t_gradw5(ripples_t_perm0(ripples_t_perm76 + ripples_t_sellt81), ripples_t_sub67, ripples_t_sub53, ripples_t_sub75, ripples_t_sub82)), ripples_t_lerp2(ripples_t_fade56, ripples_t_gradw5(ripples_t_perm0(ripples_t_perm77 + ripples_t_sellt81), ripples_t_sub55, ripples_t_sub70, ripples_t_sub75, ripples_t_sub82), ripples_t_gradw5(ripples_t_perm0(ripples_t_perm78 + ripples_t_sellt81), ripples_t_sub67, ripples_t_sub70, ripples_t_sub75, ripples_t_sub82)));
    return 0.64 * ripples_t_lerp2(ripples_t_fade1(ripples_t_sub50), ripples_t_lerp2(ripples_t_fade52, ripples_t_lerp73, ripples_t_lerp79), ripples_t_lerp2(ripples_t_fade52, ripples_t_lerp83, ripples_t_lerp84));
}

surface ripples_t_surface(
    float ntime = 0)
{
    point ripples_t_P = transform("shader", P);
    point ripples_t_vscale86 = ripples_t_P * 1.5;
    float ripples_t_vx87 = xcomp(ripples_t_vscale86);
    float ripples_t_vy88 = ycomp(ripples_t_vscale86);
    float ripples_t_vz89 = zcomp(ripples_t_vscale86);
    uniform float ripples_t_mul90 = 2 * ntime;
    point ripples_t_vec91 = point(2 * (0.5 + 0.5 * ripples_t_snoisew6(ripples_t_vx87, ripples_t_vy88, ripples_t_vz89, ripples_t_mul90, 0, 2, 0)) - 1, 2 * (0.5 + 0.5 * ripples_t_snoisew6(ripples_t_vx87, ripples_t_vy88, ripples_t_vz89, ripples_t_mul90, 101, 2, 1)) - 1, 2 * (0.5 + 0.5 * ripples_t_snoisew6(ripples_t_vx87, ripples_t_vy88, ripples_t_vz89, ripples_t_mul90, 203, 2, 1)) - 1);
    point ripples_t_vadd92 = (ripples_t_P + ripples_t_vec91 * 0.08) * 3 + point(0, 0, 0.37);
    uniform float ripples_t_mul93 = 3 * ntime;
    point ripples_t_vscale94 = ripples_t_vadd92 * 2;
    float ripples_t_div95 = 1.3 * (abs(ripples_t_snoisew6(xcomp(ripples_t_vadd92), ycomp(ripples_t_vadd92), zcomp(ripples_t_vadd92), ripples_t_mul93, 0, 3, 0)) + 0.5 * abs(ripples_t_snoisew6(xcomp(ripples_t_vscale94), ycomp(ripples_t_vscale94), zcomp(ripples_t_vscale94), ripples_t_mul93 * 2, 1, 3, 1))) / 0.6;
    float ripples_t_mul96 = 2 * min(max(pow(min(max(min(max(ripples_t_div95, 0), 1), 0), 1), 0.35), 0), 1);
    float ripples_t_min97 = min(floor(ripples_t_mul96), 1);
    point ripples_t_vsellt98 = ripples_t_min97 < 1 ? point(0.9, 1, 1) : point(0.3, 0.7, 0.85);
    point ripples_t_vsellt99 = ripples_t_min97 < 1 ? point(0.3, 0.7, 0.85) : point(0.02, 0.25, 0.45);
    float ripples_t_sub100 = ripples_t_mul96 - ripples_t_min97;
    point ripples_t_vadd101 = ((point((-0.45), (-0.5), (-0.5)) + ripples_t_vsellt98 * 1.5 + ripples_t_vsellt99 * (-1.5) + point(0.01, 0.125, 0.225)) * ripples_t_sub100 + (point(0.9, 1, 1) + ripples_t_vsellt98 * (-2.5) + ripples_t_vsellt99 * 2 + point((-0.01), (-0.125), (-0.225)))) * ripples_t_sub100 + (point((-0.45), (-0.5), (-0.5)) + ripples_t_vsellt99 * 0.5);
    point ripples_t_rgb = ripples_t_vadd101 * ripples_t_sub100 + ripples_t_vsellt98;
    color ripples_t_color = color(xcomp(ripples_t_rgb), ycomp(ripples_t_rgb), zcomp(ripples_t_rgb));
    Oi = Os;
    Ci = Os * ripples_t_color;
}
