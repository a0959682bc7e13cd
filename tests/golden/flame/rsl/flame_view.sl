/* texanim view shader (exact mode: the reference noise): generated, do not edit.
 * ntime is the normalised time in [0,1]; IR vectors are points. */

/* One hash stage: ((34 r + 10) r) mod 289 with r = v mod 289, v in 0..577;
 * every intermediate is an integer below 2^23, exact in float. */
float ta_perm0(float ta_v7)
{
    float ta_r8 = ta_v7 - 289 * floor((ta_v7 + 0.5) / 289);
    float ta_x9 = (34 * ta_r8 + 10) * ta_r8;
    float ta_h10 = ta_x9 - 289 * floor((ta_x9 + 0.5) / 289);
    return ta_h10;
}

float ta_fade1(float ta_t11)
{
    float ta_f12 = ta_t11 * ta_t11 * ta_t11 * (ta_t11 * (ta_t11 * 6 - 15) + 10);
    return ta_f12;
}

float ta_lerp2(float ta_t13; float ta_a14; float ta_b15)
{
    float ta_l16 = ta_a14 + ta_t13 * (ta_b15 - ta_a14);
    return ta_l16;
}

/* The lattice cell of v mod 289 plus the reduced seed sm, in 0..288. */
float ta_cell3(float ta_v17; float ta_sm18)
{
    float ta_fl19 = floor(ta_v17);
    float ta_c20 = ta_fl19 - 289 * floor(ta_fl19 / 289);
    ta_c20 = ta_c20 < 0 ? ta_c20 + 289 : ta_c20;
    ta_c20 = ta_c20 > 288.5 ? ta_c20 - 289 : ta_c20;
    ta_c20 = ta_c20 + ta_sm18;
    ta_c20 = ta_c20 > 288.5 ? ta_c20 - 289 : ta_c20;
    return ta_c20;
}

/* Perlin's improved-noise gradient (h mod 16) dotted with (x, y, z). */
float ta_grad4(float ta_h21; float ta_x22; float ta_y23; float ta_z24)
{
    float ta_hs25 = ta_h21 - 16 * floor(ta_h21 / 16);
    float ta_b26 = ta_hs25 - 2 * floor(ta_hs25 / 2);
    float ta_b27 = floor(ta_hs25 / 2) - 2 * floor(ta_hs25 / 4);
    float ta_u28 = ta_hs25 < 7.5 ? ta_x22 : ta_y23;
    float ta_v29 = ta_hs25 < 3.5 ? ta_y23 : (ta_hs25 < 11.5 ? ta_z24 : (ta_b26 < 0.5 ? ta_x22 : ta_z24));
    float ta_g30 = (ta_b26 < 0.5 ? ta_u28 : -ta_u28) + (ta_b27 < 0.5 ? ta_v29 : -ta_v29);
    return ta_g30;
}

/* Signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289. */
float ta_snoise5(point ta_p31; float ta_sm32)
{
    float ta_c33 = xcomp(ta_p31);
    float ta_c34 = ycomp(ta_p31);
    float ta_c35 = zcomp(ta_p31);
    float ta_i36 = ta_cell3(ta_c33, ta_sm32);
    float ta_i37 = ta_cell3(ta_c34, ta_sm32);
    float ta_i38 = ta_cell3(ta_c35, ta_sm32);
    float ta_f39 = ta_c33 - floor(ta_c33);
    float ta_f40 = ta_c34 - floor(ta_c34);
    float ta_f41 = ta_c35 - floor(ta_c35);
    float ta_g42 = ta_f39 - 1;
    float ta_g43 = ta_f40 - 1;
    float ta_g44 = ta_f41 - 1;
    float ta_u45 = ta_fade1(ta_f39);
    float ta_u46 = ta_fade1(ta_f40);
    float ta_u47 = ta_fade1(ta_f41);
    float ta_ha48 = ta_perm0(ta_i36);
    float ta_hb49 = ta_perm0(ta_i36 + 1);
    float ta_haa50 = ta_perm0(ta_ha48 + ta_i37);
    float ta_hab51 = ta_perm0(ta_ha48 + ta_i37 + 1);
    float ta_hba52 = ta_perm0(ta_hb49 + ta_i37);
    float ta_hbb53 = ta_perm0(ta_hb49 + ta_i37 + 1);
    float ta_n54 = ta_grad4(ta_perm0(ta_haa50 + ta_i38), ta_f39, ta_f40, ta_f41);
    float ta_n55 = ta_grad4(ta_perm0(ta_hba52 + ta_i38), ta_g42, ta_f40, ta_f41);
    float ta_n56 = ta_grad4(ta_perm0(ta_hab51 + ta_i38), ta_f39, ta_g43, ta_f41);
    float ta_n57 = ta_grad4(ta_perm0(ta_hbb53 + ta_i38), ta_g42, ta_g43, ta_f41);
    float ta_n58 = ta_grad4(ta_perm0(ta_haa50 + ta_i38 + 1), ta_f39, ta_f40, ta_g44);
    float ta_n59 = ta_grad4(ta_perm0(ta_hba52 + ta_i38 + 1), ta_g42, ta_f40, ta_g44);
    float ta_n60 = ta_grad4(ta_perm0(ta_hab51 + ta_i38 + 1), ta_f39, ta_g43, ta_g44);
    float ta_n61 = ta_grad4(ta_perm0(ta_hbb53 + ta_i38 + 1), ta_g42, ta_g43, ta_g44);
    float ta_y62 = ta_lerp2(ta_u46, ta_lerp2(ta_u45, ta_n54, ta_n55), ta_lerp2(ta_u45, ta_n56, ta_n57));
    float ta_y63 = ta_lerp2(ta_u46, ta_lerp2(ta_u45, ta_n58, ta_n59), ta_lerp2(ta_u45, ta_n60, ta_n61));
    float ta_z64 = ta_lerp2(ta_u47, ta_y62, ta_y63);
    float ta_s65 = 0.96 * ta_z64;
    return ta_s65;
}

/* Reference fractal sum: octave k at p * lac^k with seed + k, weight gain^k (|noise| when
 * turb > 0.5); a fractional octave count weights one more octave. */
float ta_fractal6(point ta_p66; float ta_oct67; float ta_lac68; float ta_gain69; float ta_sm70; float ta_turb71)
{
    float ta_full72 = floor(ta_oct67);
    float ta_fr73 = ta_oct67 - ta_full72;
    float ta_nb74 = ta_fr73 > 0 ? ta_full72 + 1 : ta_full72;
    float ta_f75 = 1;
    float ta_a76 = 1;
    float ta_sum77 = 0;
    float ta_sm78 = ta_sm70;
    float ta_k79;
    float ta_wk80;
    float ta_s81;
    for (ta_k79 = 0; ta_k79 < ta_nb74; ta_k79 = ta_k79 + 1) {
        ta_wk80 = ta_k79 < ta_full72 ? ta_a76 : ta_fr73 * ta_a76;
        ta_s81 = ta_snoise5(ta_p66 * ta_f75, ta_sm78);
        ta_sum77 = ta_sum77 + ta_wk80 * (ta_turb71 > 0.5 ? abs(ta_s81) : ta_s81);
        ta_f75 = ta_f75 * ta_lac68;
        ta_a76 = ta_a76 * ta_gain69;
        ta_sm78 = ta_sm78 + 1;
        ta_sm78 = ta_sm78 > 288.5 ? ta_sm78 - 289 : ta_sm78;
    }
    return ta_sum77;
}

surface ta_view(
    float ntime = 0)
{
    /* The reference camera: orthographic, down -z onto the plane z = 0;
     * P lies on the view window there: the texture point is P. */
    point ta_w119 = transform("shader", P);
    point ta_P = point(xcomp(ta_w119), ycomp(ta_w119), 0);
    float ta_vy82 = ycomp(ta_P);
    float ta_sub83 = ta_vy82 - (-1);
    float ta_div84 = ta_sub83 / 1.9;
    float ta_sub85 = 1 - ta_div84;
    float ta_vx86 = xcomp(ta_P);
    float ta_div87 = ta_vx86 / 0.55;
    float ta_mul88 = ta_div87 * ta_div87;
    float ta_sub89 = ta_sub85 - ta_mul88;
    uniform float ta_mul90 = 18.84955592153876 * ntime;
    uniform float ta_cos91 = cos(ta_mul90);
    uniform float ta_mul92 = 0.2 * ta_cos91;
    uniform float ta_sub93 = 1 - ta_mul92;
    uniform float ta_mul94 = 0.05 * ta_sub93;
    uniform point ta_vscale95 = point(1, 0, 0) * ta_mul94;
    uniform float ta_sin96 = sin(ta_mul90);
    uniform float ta_mul97 = 0.2 * ta_sin96;
    uniform float ta_sub98 = 0 - ta_mul97;
    uniform float ta_mul99 = 0.05 * ta_sub98;
    uniform point ta_vscale100 = point(0, 0, 1) * ta_mul99;
    uniform point ta_vadd101 = ta_vscale95 + ta_vscale100;
    uniform float ta_mul102 = 1.5 * ntime;
    uniform float ta_neg103 = -ta_mul102;
    uniform point ta_vscale104 = point(0, (-1), 0) * ta_neg103;
    uniform point ta_vadd105 = ta_vadd101 + ta_vscale104;
    point ta_vsub106 = ta_P - ta_vadd105;
    point ta_vscale107 = ta_vsub106 * 4;
    float ta_snoise108 = ta_snoise5(ta_vscale107, 0);
    point ta_vec109 = point(ta_snoise108, ta_snoise108, ta_snoise108);
    point ta_vscale110 = ta_vec109 * 0.05;
    point ta_vadd111 = ta_vsub106 + ta_vscale110;
    point ta_vscale112 = ta_vadd111 * 3;
    point ta_vmul113 = point(xcomp(ta_vscale112) * xcomp(point(1, 0.5, 1)), ycomp(ta_vscale112) * ycomp(point(1, 0.5, 1)), zcomp(ta_vscale112) * zcomp(point(1, 0.5, 1)));
    float ta_turb114 = ta_fractal6(ta_vmul113, 5, 2, 0.5, 0, 1);
    float ta_mul115 = 0.9 * ta_turb114;
    float ta_sub116 = ta_sub89 - ta_mul115;
    float ta_clamp117 = min(max(ta_sub116, 0), 1);
    point ta_splinev118 = spline("catmull-rom", ta_clamp117, point(0, 0, 0), point(0, 0, 0), point(0.35, 0.02, 0), point(0.85, 0.18, 0.01), point(1, 0.55, 0.08), point(1, 0.9, 0.45), point(1, 1, 0.9), point(1, 1, 0.9));
    color ta_color = color(xcomp(ta_splinev118), ycomp(ta_splinev118), zcomp(ta_splinev118));
    Oi = Os;
    Ci = Os * ta_color;
}
