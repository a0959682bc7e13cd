/* texanim view shader (exact mode: the reference noise): generated, do not edit.
 * ntime is the normalised time in [0,1]; IR vectors are points. */

/* One hash stage: ((34 r + 10) r) mod 289 with r = v mod 289, v in 0..577;
 * every intermediate is an integer below 2^23, exact in float. */
float ta_perm0(float ta_v8)
{
    float ta_r9 = ta_v8 - 289 * floor((ta_v8 + 0.5) / 289);
    float ta_x10 = (34 * ta_r9 + 10) * ta_r9;
    float ta_h11 = ta_x10 - 289 * floor((ta_x10 + 0.5) / 289);
    return ta_h11;
}

float ta_fade1(float ta_t12)
{
    float ta_f13 = ta_t12 * ta_t12 * ta_t12 * (ta_t12 * (ta_t12 * 6 - 15) + 10);
    return ta_f13;
}

float ta_lerp2(float ta_t14; float ta_a15; float ta_b16)
{
    float ta_l17 = ta_a15 + ta_t14 * (ta_b16 - ta_a15);
    return ta_l17;
}

/* The lattice cell of v mod 289 plus the reduced seed sm, in 0..288. */
float ta_cell3(float ta_v18; float ta_sm19)
{
    float ta_fl20 = floor(ta_v18);
    float ta_c21 = ta_fl20 - 289 * floor(ta_fl20 / 289);
    ta_c21 = ta_c21 < 0 ? ta_c21 + 289 : ta_c21;
    ta_c21 = ta_c21 > 288.5 ? ta_c21 - 289 : ta_c21;
    ta_c21 = ta_c21 + ta_sm19;
    ta_c21 = ta_c21 > 288.5 ? ta_c21 - 289 : ta_c21;
    return ta_c21;
}

/* The w lattice cell of v mod wp (1..289) plus sm mod wp. */
float ta_cellw4(float ta_v22; float ta_sm23; float ta_wp24)
{
    float ta_fl25 = floor(ta_v22);
    float ta_c26 = ta_fl25 - ta_wp24 * floor(ta_fl25 / ta_wp24);
    float ta_sw27 = ta_sm23 - ta_wp24 * floor(ta_sm23 / ta_wp24);
    ta_c26 = ta_c26 < 0 ? ta_c26 + ta_wp24 : ta_c26;
    ta_c26 = ta_c26 > ta_wp24 - 0.5 ? ta_c26 - ta_wp24 : ta_c26;
    ta_c26 = ta_c26 + ta_sw27;
    ta_c26 = ta_c26 > ta_wp24 - 0.5 ? ta_c26 - ta_wp24 : ta_c26;
    return ta_c26;
}

/* The 4-D gradient of entry h mod 32: zero on axis (h mod 32) / 8, and on
 * the other three axes, in order, the signs of bits 0, 1, 2 (set = -). */
float ta_gradw5(float ta_h28; float ta_x29; float ta_y30; float ta_z31; float ta_w32)
{
    float ta_hs33 = ta_h28 - 32 * floor(ta_h28 / 32);
    float ta_ax34 = floor(ta_hs33 / 8);
    float ta_s35 = ta_hs33 - 8 * ta_ax34;
    float ta_b36 = ta_s35 - 2 * floor(ta_s35 / 2);
    float ta_b37 = floor(ta_s35 / 2) - 2 * floor(ta_s35 / 4);
    float ta_b38 = floor(ta_s35 / 4);
    float ta_a39 = ta_ax34 < 0.5 ? ta_y30 : ta_x29;
    float ta_a40 = ta_ax34 < 1.5 ? ta_z31 : ta_y30;
    float ta_a41 = ta_ax34 < 2.5 ? ta_w32 : ta_z31;
    float ta_g42 = (ta_b36 < 0.5 ? ta_a39 : -ta_a39) + (ta_b37 < 0.5 ? ta_a40 : -ta_a40) + (ta_b38 < 0.5 ? ta_a41 : -ta_a41);
    return ta_g42;
}

/* Signed 4-D reference noise 0.64 n in [-1,1]; periodic in w with the
 * integer period wp (1..289). */
float ta_snoisew6(point ta_p43; float ta_w44; float ta_sm45; float ta_wp46)
{
    float ta_c47 = xcomp(ta_p43);
    float ta_c48 = ycomp(ta_p43);
    float ta_c49 = zcomp(ta_p43);
    float ta_i50 = ta_cell3(ta_c47, ta_sm45);
    float ta_i51 = ta_cell3(ta_c48, ta_sm45);
    float ta_i52 = ta_cell3(ta_c49, ta_sm45);
    float ta_f53 = ta_c47 - floor(ta_c47);
    float ta_f54 = ta_c48 - floor(ta_c48);
    float ta_f55 = ta_c49 - floor(ta_c49);
    float ta_g56 = ta_f53 - 1;
    float ta_g57 = ta_f54 - 1;
    float ta_g58 = ta_f55 - 1;
    float ta_u59 = ta_fade1(ta_f53);
    float ta_u60 = ta_fade1(ta_f54);
    float ta_u61 = ta_fade1(ta_f55);
    float ta_ha62 = ta_perm0(ta_i50);
    float ta_hb63 = ta_perm0(ta_i50 + 1);
    float ta_haa64 = ta_perm0(ta_ha62 + ta_i51);
    float ta_hab65 = ta_perm0(ta_ha62 + ta_i51 + 1);
    float ta_hba66 = ta_perm0(ta_hb63 + ta_i51);
    float ta_hbb67 = ta_perm0(ta_hb63 + ta_i51 + 1);
    float ta_iw68 = ta_cellw4(ta_w44, ta_sm45, ta_wp46);
    float ta_iw69 = ta_iw68 + 1 > ta_wp46 - 0.5 ? 0 : ta_iw68 + 1;
    float ta_fw70 = ta_w44 - floor(ta_w44);
    float ta_gw71 = ta_fw70 - 1;
    float ta_uw72 = ta_fade1(ta_fw70);
    float ta_haaa73 = ta_perm0(ta_haa64 + ta_i52);
    float ta_hbaa74 = ta_perm0(ta_hba66 + ta_i52);
    float ta_haba75 = ta_perm0(ta_hab65 + ta_i52);
    float ta_hbba76 = ta_perm0(ta_hbb67 + ta_i52);
    float ta_haab77 = ta_perm0(ta_haa64 + ta_i52 + 1);
    float ta_hbab78 = ta_perm0(ta_hba66 + ta_i52 + 1);
    float ta_habb79 = ta_perm0(ta_hab65 + ta_i52 + 1);
    float ta_hbbb80 = ta_perm0(ta_hbb67 + ta_i52 + 1);
    float ta_n81 = ta_gradw5(ta_perm0(ta_haaa73 + ta_iw68), ta_f53, ta_f54, ta_f55, ta_fw70);
    float ta_n82 = ta_gradw5(ta_perm0(ta_hbaa74 + ta_iw68), ta_g56, ta_f54, ta_f55, ta_fw70);
    float ta_n83 = ta_gradw5(ta_perm0(ta_haba75 + ta_iw68), ta_f53, ta_g57, ta_f55, ta_fw70);
    float ta_n84 = ta_gradw5(ta_perm0(ta_hbba76 + ta_iw68), ta_g56, ta_g57, ta_f55, ta_fw70);
    float ta_n85 = ta_gradw5(ta_perm0(ta_haab77 + ta_iw68), ta_f53, ta_f54, ta_g58, ta_fw70);
    float ta_n86 = ta_gradw5(ta_perm0(ta_hbab78 + ta_iw68), ta_g56, ta_f54, ta_g58, ta_fw70);
    float ta_n87 = ta_gradw5(ta_perm0(ta_habb79 + ta_iw68), ta_f53, ta_g57, ta_g58, ta_fw70);
    float ta_n88 = ta_gradw5(ta_perm0(ta_hbbb80 + ta_iw68), ta_g56, ta_g57, ta_g58, ta_fw70);
    float ta_y89 = ta_lerp2(ta_u60, ta_lerp2(ta_u59, ta_n81, ta_n82), ta_lerp2(ta_u59, ta_n83, ta_n84));
    float ta_y90 = ta_lerp2(ta_u60, ta_lerp2(ta_u59, ta_n85, ta_n86), ta_lerp2(ta_u59, ta_n87, ta_n88));
    float ta_r91 = ta_lerp2(ta_u61, ta_y89, ta_y90);
    float ta_n92 = ta_gradw5(ta_perm0(ta_haaa73 + ta_iw69), ta_f53, ta_f54, ta_f55, ta_gw71);
    float ta_n93 = ta_gradw5(ta_perm0(ta_hbaa74 + ta_iw69), ta_g56, ta_f54, ta_f55, ta_gw71);
    float ta_n94 = ta_gradw5(ta_perm0(ta_haba75 + ta_iw69), ta_f53, ta_g57, ta_f55, ta_gw71);
    float ta_n95 = ta_gradw5(ta_perm0(ta_hbba76 + ta_iw69), ta_g56, ta_g57, ta_f55, ta_gw71);
    float ta_n96 = ta_gradw5(ta_perm0(ta_haab77 + ta_iw69), ta_f53, ta_f54, ta_g58, ta_gw71);
    float ta_n97 = ta_gradw5(ta_perm0(ta_hbab78 + ta_iw69), ta_g56, ta_f54, ta_g58, ta_gw71);
    float ta_n98 = ta_gradw5(ta_perm0(ta_habb79 + ta_iw69), ta_f53, ta_g57, ta_g58, ta_gw71);
    float ta_n99 = ta_gradw5(ta_perm0(ta_hbbb80 + ta_iw69), ta_g56, ta_g57, ta_g58, ta_gw71);
    float ta_y100 = ta_lerp2(ta_u60, ta_lerp2(ta_u59, ta_n92, ta_n93), ta_lerp2(ta_u59, ta_n94, ta_n95));
    float ta_y101 = ta_lerp2(ta_u60, ta_lerp2(ta_u59, ta_n96, ta_n97), ta_lerp2(ta_u59, ta_n98, ta_n99));
    float ta_r102 = ta_lerp2(ta_u61, ta_y100, ta_y101);
    float ta_s103 = 0.64 * ta_lerp2(ta_uw72, ta_r91, ta_r102);
    return ta_s103;
}

/* Reference fractal sum: octave k at p * lac^k with seed + k, weight gain^k (|noise| when
 * turb > 0.5); a fractional octave count weights one more octave. */
float ta_fractalw7(point ta_p104; float ta_w105; float ta_oct106; float ta_lac107; float ta_gain108; float ta_sm109; float ta_wp110; float ta_turb111)
{
    float ta_full112 = floor(ta_oct106);
    float ta_fr113 = ta_oct106 - ta_full112;
    float ta_nb114 = ta_fr113 > 0 ? ta_full112 + 1 : ta_full112;
    float ta_f115 = 1;
    float ta_a116 = 1;
    float ta_sum117 = 0;
    float ta_sm118 = ta_sm109;
    float ta_k119;
    float ta_wk120;
    float ta_s121;
    for (ta_k119 = 0; ta_k119 < ta_nb114; ta_k119 = ta_k119 + 1) {
        ta_wk120 = ta_k119 < ta_full112 ? ta_a116 : ta_fr113 * ta_a116;
        ta_s121 = ta_snoisew6(ta_p104 * ta_f115, ta_w105 * ta_f115, ta_sm118, ta_wp110);
        ta_sum117 = ta_sum117 + ta_wk120 * (ta_turb111 > 0.5 ? abs(ta_s121) : ta_s121);
        ta_f115 = ta_f115 * ta_lac107;
        ta_a116 = ta_a116 * ta_gain108;
        ta_sm118 = ta_sm118 + 1;
        ta_sm118 = ta_sm118 > 288.5 ? ta_sm118 - 289 : ta_sm118;
    }
    return ta_sum117;
}

surface ta_view(
    float ntime = 0)
{
    /* The reference camera: orthographic, down -z onto the plane z = 0;
     * P lies on the view window there: the texture point is P. */
    point ta_w130 = transform("shader", P);
    point ta_P = point(xcomp(ta_w130), ycomp(ta_w130), 0);
    point ta_vscale122 = ta_P * 2;
    point ta_vadd123 = ta_vscale122 + point(0.3, 0.1, 0.37);
    uniform float ta_mul124 = 3 * ntime;
    float ta_fbm125 = ta_fractalw7(ta_vadd123, ta_mul124, 7, 2, 0.5, 0, 3, 0);
    float ta_mul126 = 0.8 * ta_fbm125;
    float ta_add127 = 0.5 + ta_mul126;
    float ta_smoothstep128 = smoothstep(0.45, 0.95, ta_add127);
    point ta_splinev129 = spline("linear", ta_smoothstep128, point(0.2, 0.4, 0.85), point(0.2, 0.4, 0.85), point(0.5, 0.65, 0.9), point(0.95, 0.95, 0.97), point(1, 1, 1), point(1, 1, 1));
    color ta_color = color(xcomp(ta_splinev129), ycomp(ta_splinev129), zcomp(ta_splinev129));
    Oi = Os;
    Ci = Os * ta_color;
}
