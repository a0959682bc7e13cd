/* texanim displacement shader (exact mode: the reference noise): generated, do not edit.
 * ntime is the normalised time in [0,1]; IR vectors are points. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
float ta_perm0(float ta_v6)
{
    float ta_imod7 = ta_v6 - 289 * floor((ta_v6 + 0.5) / 289);
    float ta_mul8 = (34 * ta_imod7 + 10) * ta_imod7;
    return ta_mul8 - 289 * floor((ta_mul8 + 0.5) / 289);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
float ta_fade1(float ta_t10)
{
    return ta_t10 * ta_t10 * ta_t10 * (ta_t10 * (ta_t10 * 6 - 15) + 10);
}

/* a + t (b - a) */
float ta_lerp2(float ta_t12; float ta_a13; float ta_b14)
{
    return ta_a13 + ta_t12 * (ta_b14 - ta_a13);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
float ta_cell3(float ta_v16; float ta_sm17)
{
    float ta_add18 = floor(ta_v16) + ta_sm17;
    float ta_sub19 = ta_add18 - 289 * floor(ta_add18 * 0.0034602076124567475);
    float ta_sellt20 = ta_sub19 < 0 ? ta_sub19 + 289 : ta_sub19;
    return ta_sellt20 < 288.5 ? ta_sellt20 : ta_sellt20 - 289;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
float ta_grad4(float ta_h22; float ta_x23; float ta_y24; float ta_z25)
{
    float ta_imod26 = ta_h22 - 16 * floor((ta_h22 + 0.5) / 16);
    float ta_imod27 = ta_imod26 - 2 * floor((ta_imod26 + 0.5) / 2);
    float ta_sellt28 = ta_imod26 < 7.5 ? ta_x23 : ta_y24;
    float ta_floor29 = floor(ta_imod26 * 0.5);
    float ta_sellt30 = ta_imod26 < 3.5 ? ta_y24 : (ta_imod26 < 11.5 ? ta_z25 : (ta_imod27 < 0.5 ? ta_x23 : ta_z25));
    return (ta_imod27 < 0.5 ? ta_sellt28 : -ta_sellt28) + (ta_floor29 - 2 * floor((ta_floor29 + 0.5) / 2) < 0.5 ? ta_sellt30 : -ta_sellt30);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
float ta_snoise5(float ta_x32; float ta_y33; float ta_z34; float ta_sm35)
{
    float ta_sub36 = ta_z34 - floor(ta_z34);
    float ta_sub37 = ta_y33 - floor(ta_y33);
    float ta_fade38 = ta_fade1(ta_sub37);
    float ta_sub39 = ta_x32 - floor(ta_x32);
    float ta_fade40 = ta_fade1(ta_sub39);
    float ta_cell41 = ta_cell3(ta_x32, ta_sm35);
    float ta_cell42 = ta_cell3(ta_y33, ta_sm35);
    float ta_add43 = ta_perm0(ta_cell41) + ta_cell42;
    float ta_cell44 = ta_cell3(ta_z34, ta_sm35);
    float ta_add45 = ta_perm0(ta_add43) + ta_cell44;
    float ta_add46 = ta_perm0(ta_cell41 + 1) + ta_cell42;
    float ta_add47 = ta_perm0(ta_add46) + ta_cell44;
    float ta_sub48 = ta_sub39 - 1;
    float ta_add49 = ta_perm0(ta_add43 + 1) + ta_cell44;
    float ta_sub50 = ta_sub37 - 1;
    float ta_add51 = ta_perm0(ta_add46 + 1) + ta_cell44;
    float ta_sub52 = ta_sub36 - 1;
    float ta_lerp53 = ta_lerp2(ta_fade38, ta_lerp2(ta_fade40, ta_grad4(ta_perm0(ta_add45 + 1), ta_sub39, ta_sub37, ta_sub52), ta_grad4(ta_perm0(ta_add47 + 1), ta_sub48, ta_sub37, ta_sub52)), ta_lerp2(ta_fade40, ta_grad4(ta_perm0(ta_add49 + 1), ta_sub39, ta_sub50, ta_sub52), ta_grad4(ta_perm0(ta_add51 + 1), ta_sub48, ta_sub50, ta_sub52)));
    return 0.96 * ta_lerp2(ta_fade1(ta_sub36), ta_lerp2(ta_fade38, ta_lerp2(ta_fade40, ta_grad4(ta_perm0(ta_add45), ta_sub39, ta_sub37, ta_sub36), ta_grad4(ta_perm0(ta_add47), ta_sub48, ta_sub37, ta_sub36)), ta_lerp2(ta_fade40, ta_grad4(ta_perm0(ta_add49), ta_sub39, ta_sub50, ta_sub36), ta_grad4(ta_perm0(ta_add51), ta_sub48, ta_sub50, ta_sub36))), ta_lerp53);
}

displacement ta_displace(
    float ntime = 0;
    float Km = 0.1)
{
    point ta_P = transform("shader", P);
    uniform float ta_clamp55 = min(max(ntime, 0), 1);
    point ta_vadd56 = ta_P * 1.5 + point(0.3, 0.1, 0.7);
    uniform float ta_add57 = 0.5 + 0.2 * ta_clamp55;
    point ta_vscale58 = ta_vadd56 * 2;
    uniform float ta_mul59 = ta_add57 * ta_add57;
    point ta_vscale60 = ta_vadd56 * 4;
    float ta_add61 = ta_snoise5(xcomp(ta_vadd56), ycomp(ta_vadd56), zcomp(ta_vadd56), 0) + ta_add57 * ta_snoise5(xcomp(ta_vscale58), ycomp(ta_vscale58), zcomp(ta_vscale58), 1) + ta_mul59 * ta_snoise5(xcomp(ta_vscale60), ycomp(ta_vscale60), zcomp(ta_vscale60), 2);
    uniform float ta_mul62 = ta_mul59 * ta_add57;
    point ta_vscale63 = ta_vadd56 * 8;
    uniform float ta_mul64 = ta_mul62 * ta_add57;
    point ta_vscale65 = ta_vadd56 * 16;
    uniform float ta_mul66 = ta_mul64 * ta_add57;
    point ta_vscale67 = ta_vadd56 * 32;
    float ta_add68 = ta_add61 + ta_mul62 * ta_snoise5(xcomp(ta_vscale63), ycomp(ta_vscale63), zcomp(ta_vscale63), 3) + ta_mul64 * ta_snoise5(xcomp(ta_vscale65), ycomp(ta_vscale65), zcomp(ta_vscale65), 4) + ta_mul66 * ta_snoise5(xcomp(ta_vscale67), ycomp(ta_vscale67), zcomp(ta_vscale67), 5);
    uniform float ta_mul69 = ta_mul66 * ta_add57;
    point ta_vscale70 = ta_vadd56 * 64;
    point ta_vscale71 = ta_vadd56 * 128;
    float ta_mul72 = 0.5 * (2.5 + (-1.25) * pow(ta_clamp55, 2)) * (ta_add68 + ta_mul69 * ta_snoise5(xcomp(ta_vscale70), ycomp(ta_vscale70), zcomp(ta_vscale70), 6) + ta_mul69 * ta_add57 * ta_snoise5(xcomp(ta_vscale71), ycomp(ta_vscale71), zcomp(ta_vscale71), 7));
    float ta_value = 0.5 + ta_mul72;
    P = P + Km * (ta_value - 0.5) * normalize(N);
    N = calculatenormal(P);
}
