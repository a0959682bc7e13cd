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
    /* The reference camera: perspective, eye (0, 0, 4), fov 35, onto the sphere of radius 1.
     * P is the window coordinate; along (sx, sy, -1), with q = sx^2 + sy^2,
     * (1 + q) s^2 - 2 D s + D^2 - r^2 = 0 and its discriminant r^2 - q (D^2 - r^2)
     * (a miss where negative); the eye is outside: the nearer root
     * s = (D^2 - r^2) / (D + sqrt), z = (D sqrt + r^2) / (D + sqrt). */
    point ta_w143 = transform("shader", P);
    float ta_sx144 = xcomp(ta_w143) * 0.3152987888789835;
    float ta_sy145 = ycomp(ta_w143) * 0.3152987888789835;
    float ta_q146 = ta_sx144 * ta_sx144 + ta_sy145 * ta_sy145;
    float ta_disc147 = 1 - ta_q146 * 15;
    float ta_sq148 = sqrt(max(ta_disc147, 0));
    float ta_s149 = 15 / (4 + ta_sq148);
    point ta_P = point(ta_s149 * ta_sx144, ta_s149 * ta_sy145, (4 * ta_sq148 + 1) / (4 + ta_sq148));
    float ta_hit150 = ta_disc147 < 0 ? 0 : 1;
    float ta_nx151 = xcomp(ta_P) / 1;
    float ta_ny152 = ycomp(ta_P) / 1;
    float ta_nz153 = zcomp(ta_P) / 1;
    point ta_vscale82 = ta_P * 2.5;
    point ta_vadd83 = ta_vscale82 + point(0.5, 0.2, 0.37);
    float ta_fbm84 = ta_fractal6(ta_vadd83, 5, 2, 0.5, 0, 0);
    float ta_mul85 = 0.6 * ta_fbm84;
    float ta_add86 = 0.5 + ta_mul85;
    float ta_dot87 = xcomp(ta_P) * xcomp(point(0, 1, 0)) + ycomp(ta_P) * ycomp(point(0, 1, 0)) + zcomp(ta_P) * zcomp(point(0, 1, 0));
    point ta_vscale88 = ta_P * 3;
    point ta_vadd89 = ta_vscale88 + point(0, 0, 0.11);
    float ta_turb90 = ta_fractal6(ta_vadd89, 4, 2, 0.5, 0, 1);
    float ta_mul91 = 0.3 * ta_turb90;
    float ta_add92 = ta_dot87 + ta_mul91;
    float ta_mul93 = 14 * ta_add92;
    float ta_clamp94 = min(max(ta_mul93, (-1e+15)), 1e+15);
    float ta_sin95 = sin(ta_clamp94);
    float ta_mul96 = 0.5 * ta_sin95;
    float ta_add97 = 0.5 + ta_mul96;
    float ta_mul98 = 0.3 * ta_add97;
    float ta_add99 = ta_add86 + ta_mul98;
    float ta_mul100 = 0.77 * ta_add99;
    uniform float ta_clamp101 = min(max(ntime, 0), 1);
    uniform float ta_mul102 = ta_clamp101 * 2;
    uniform float ta_floor103 = floor(ta_mul102);
    uniform float ta_clamp104 = min(max(ta_floor103, 0), 1);
    uniform float ta_sellt105 = ta_clamp104 < 0.5 ? 0.15 : 0.5;
    uniform float ta_sellt106 = ta_clamp104 < 0.5 ? 0.35 : 0.45;
    uniform float ta_sellt107 = ta_clamp104 < 0.5 ? 0.05 : 0.05;
    uniform point ta_vec108 = point(ta_sellt105, ta_sellt106, ta_sellt107);
    uniform float ta_sellt109 = ta_clamp104 < 0.5 ? 0.5 : 0.35;
    uniform float ta_sellt110 = ta_clamp104 < 0.5 ? 0.45 : 0.02;
    uniform float ta_sellt111 = ta_clamp104 < 0.5 ? 0.05 : 0.02;
    uniform point ta_vec112 = point(ta_sellt109, ta_sellt110, ta_sellt111);
    uniform float ta_sub113 = ta_mul102 - ta_clamp104;
    uniform point ta_vmix114 = ta_vec108 * (1 - ta_sub113) + ta_vec112 * ta_sub113;
    uniform float ta_sellt115 = ta_clamp104 < 0.5 ? 0.3 : 0.75;
    uniform float ta_sellt116 = ta_clamp104 < 0.5 ? 0.55 : 0.65;
    uniform float ta_sellt117 = ta_clamp104 < 0.5 ? 0.1 : 0.1;
    uniform point ta_vec118 = point(ta_sellt115, ta_sellt116, ta_sellt117);
    uniform float ta_sellt119 = ta_clamp104 < 0.5 ? 0.75 : 0.6;
    uniform float ta_sellt120 = ta_clamp104 < 0.5 ? 0.65 : 0.05;
    uniform float ta_sellt121 = ta_clamp104 < 0.5 ? 0.1 : 0.03;
    uniform point ta_vec122 = point(ta_sellt119, ta_sellt120, ta_sellt121);
    uniform point ta_vmix123 = ta_vec118 * (1 - ta_sub113) + ta_vec122 * ta_sub113;
    uniform float ta_sellt124 = ta_clamp104 < 0.5 ? 0.45 : 0.85;
    uniform float ta_sellt125 = ta_clamp104 < 0.5 ? 0.7 : 0.75;
    uniform float ta_sellt126 = ta_clamp104 < 0.5 ? 0.15 : 0.2;
    uniform point ta_vec127 = point(ta_sellt124, ta_sellt125, ta_sellt126);
    uniform float ta_sellt128 = ta_clamp104 < 0.5 ? 0.85 : 0.8;
    uniform float ta_sellt129 = ta_clamp104 < 0.5 ? 0.75 : 0.15;
    uniform float ta_sellt130 = ta_clamp104 < 0.5 ? 0.2 : 0.05;
    uniform point ta_vec131 = point(ta_sellt128, ta_sellt129, ta_sellt130);
    uniform point ta_vmix132 = ta_vec127 * (1 - ta_sub113) + ta_vec131 * ta_sub113;
    uniform float ta_sellt133 = ta_clamp104 < 0.5 ? 0.6 : 0.9;
    uniform float ta_sellt134 = ta_clamp104 < 0.5 ? 0.8 : 0.85;
    uniform float ta_sellt135 = ta_clamp104 < 0.5 ? 0.3 : 0.4;
    uniform point ta_vec136 = point(ta_sellt133, ta_sellt134, ta_sellt135);
    uniform float ta_sellt137 = ta_clamp104 < 0.5 ? 0.9 : 0.9;
    uniform float ta_sellt138 = ta_clamp104 < 0.5 ? 0.85 : 0.45;
    uniform float ta_sellt139 = ta_clamp104 < 0.5 ? 0.4 : 0.2;
    uniform point ta_vec140 = point(ta_sellt137, ta_sellt138, ta_sellt139);
    uniform point ta_vmix141 = ta_vec136 * (1 - ta_sub113) + ta_vec140 * ta_sub113;
    point ta_splinev142 = spline("linear", ta_mul100, ta_vmix114, ta_vmix114, ta_vmix123, ta_vmix132, ta_vmix141, ta_vmix141);
    color ta_color = color(xcomp(ta_splinev142), ycomp(ta_splinev142), zcomp(ta_splinev142));
    Oi = Os;
    if (ta_hit150 > 0.5) {
        /* Lambert: ambient + (1 - ambient) max(0, N . L) */
        Ci = Os * (ta_color * (0.2 + 0.8 * max(0, ta_nx151 * (-0.48507125007266594) + ta_ny152 * 0.48507125007266594 + ta_nz153 * 0.7276068751089989)));
    } else {
        Ci = Os * color(0, 0, 0);
    }
}
