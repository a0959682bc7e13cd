/* texanim displacement shader (exact mode: the reference noise): generated, do not edit.
 * ntime is the normalised time in [0,1]; IR vectors are points. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
float smoke_perm0(float smoke_v6)
{
    float smoke_imod7 = smoke_v6 - 289 * floor((smoke_v6 + 0.5) / 289);
    float smoke_mul8 = (34 * smoke_imod7 + 10) * smoke_imod7;
    return smoke_mul8 - 289 * floor((smoke_mul8 + 0.5) / 289);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
float smoke_fade1(float smoke_t10)
{
    return smoke_t10 * smoke_t10 * smoke_t10 * (smoke_t10 * (smoke_t10 * 6 - 15) + 10);
}

/* a + t (b - a) */
float smoke_lerp2(float smoke_t12; float smoke_a13; float smoke_b14)
{
    return smoke_a13 + smoke_t12 * (smoke_b14 - smoke_a13);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
float smoke_cell3(float smoke_v16; float smoke_sm17)
{
    float smoke_add18 = floor(smoke_v16) + smoke_sm17;
    float smoke_sub19 = smoke_add18 - 289 * floor(smoke_add18 * 0.0034602076124567475);
    float smoke_sellt20 = smoke_sub19 < 0 ? smoke_sub19 + 289 : smoke_sub19;
    return smoke_sellt20 < 288.5 ? smoke_sellt20 : smoke_sellt20 - 289;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
float smoke_grad4(float smoke_h22; float smoke_x23; float smoke_y24; float smoke_z25)
{
    float smoke_imod26 = smoke_h22 - 16 * floor((smoke_h22 + 0.5) / 16);
    float smoke_imod27 = smoke_imod26 - 2 * floor((smoke_imod26 + 0.5) / 2);
    float smoke_sellt28 = smoke_imod26 < 7.5 ? smoke_x23 : smoke_y24;
    float smoke_floor29 = floor(smoke_imod26 * 0.5);
    float smoke_sellt30 = smoke_imod26 < 3.5 ? smoke_y24 : (smoke_imod26 < 11.5 ? smoke_z25 : (smoke_imod27 < 0.5 ? smoke_x23 : smoke_z25));
    return (smoke_imod27 < 0.5 ? smoke_sellt28 : -smoke_sellt28) + (smoke_floor29 - 2 * floor((smoke_floor29 + 0.5) / 2) < 0.5 ? smoke_sellt30 : -smoke_sellt30);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
float smoke_snoise5(float smoke_x32; float smoke_y33; float smoke_z34; float smoke_sm35)
{
    float smoke_sub36 = smoke_z34 - floor(smoke_z34);
    float smoke_sub37 = smoke_y33 - floor(smoke_y33);
    float smoke_fade38 = smoke_fade1(smoke_sub37);
    float smoke_sub39 = smoke_x32 - floor(smoke_x32);
    float smoke_fade40 = smoke_fade1(smoke_sub39);
    float smoke_cell41 = smoke_cell3(smoke_x32, smoke_sm35);
    float smoke_cell42 = smoke_cell3(smoke_y33, smoke_sm35);
    float smoke_add43 = smoke_perm0(smoke_cell41) + smoke_cell42;
    float smoke_cell44 = smoke_cell3(smoke_z34, smoke_sm35);
    float smoke_add45 = smoke_perm0(smoke_add43) + smoke_cell44;
    float smoke_add46 = smoke_perm0(smoke_cell41 + 1) + smoke_cell42;
    float smoke_add47 = smoke_perm0(smoke_add46) + smoke_cell44;
    float smoke_sub48 = smoke_sub39 - 1;
    float smoke_add49 = smoke_perm0(smoke_add43 + 1) + smoke_cell44;
    float smoke_sub50 = smoke_sub37 - 1;
    float smoke_add51 = smoke_perm0(smoke_add46 + 1) + smoke_cell44;
    float smoke_sub52 = smoke_sub36 - 1;
    float smoke_lerp53 = smoke_lerp2(smoke_fade38, smoke_lerp2(smoke_fade40, smoke_grad4(smoke_perm0(smoke_add45 + 1), smoke_sub39, smoke_sub37, smoke_sub52), smoke_grad4(smoke_perm0(smoke_add47 + 1), smoke_sub48, smoke_sub37, smoke_sub52)), smoke_lerp2(smoke_fade40, smoke_grad4(smoke_perm0(smoke_add49 + 1), smoke_sub39, smoke_sub50, smoke_sub52), smoke_grad4(smoke_perm0(smoke_add51 + 1), smoke_sub48, smoke_sub50, smoke_sub52)));
    return 0.96 * smoke_lerp2(smoke_fade1(smoke_sub36), smoke_lerp2(smoke_fade38, smoke_lerp2(smoke_fade40, smoke_grad4(smoke_perm0(smoke_add45), smoke_sub39, smoke_sub37, smoke_sub36), smoke_grad4(smoke_perm0(smoke_add47), smoke_sub48, smoke_sub37, smoke_sub36)), smoke_lerp2(smoke_fade40, smoke_grad4(smoke_perm0(smoke_add49), smoke_sub39, smoke_sub50, smoke_sub36), smoke_grad4(smoke_perm0(smoke_add51), smoke_sub48, smoke_sub50, smoke_sub36))), smoke_lerp53);
}

displacement smoke_displace(
    float ntime = 0;
    float Km = 0.1)
{
    point smoke_P = transform("shader", P);
    uniform float smoke_mul55 = 6.283185307179586 * ntime;
    point smoke_vadd56 = smoke_P + ((point(1, 0, 0) * cos(smoke_mul55) + point(0, 0, 1) * sin(smoke_mul55) - point(1, 0, 0)) * 0.15 + point(0, (-1), 0) * (1.2 * ntime));
    point smoke_vscale57 = smoke_vadd56 * 2;
    point smoke_vscale58 = smoke_vscale57 * 2;
    point smoke_vscale59 = smoke_vscale57 * 4;
    float smoke_add60 = abs(smoke_snoise5(xcomp(smoke_vscale57), ycomp(smoke_vscale57), zcomp(smoke_vscale57), 0)) + 0.5 * abs(smoke_snoise5(xcomp(smoke_vscale58), ycomp(smoke_vscale58), zcomp(smoke_vscale58), 1)) + 0.25 * abs(smoke_snoise5(xcomp(smoke_vscale59), ycomp(smoke_vscale59), zcomp(smoke_vscale59), 2));
    point smoke_vadd61 = (smoke_vadd56 + point(smoke_add60, smoke_add60, smoke_add60) * 0.12) * 2.5 + point(0.1, 0.2, 0.37);
    point smoke_vscale62 = smoke_vadd61 * 2;
    point smoke_vscale63 = smoke_vadd61 * 4;
    float smoke_add64 = abs(smoke_snoise5(xcomp(smoke_vadd61), ycomp(smoke_vadd61), zcomp(smoke_vadd61), 0)) + 0.5 * abs(smoke_snoise5(xcomp(smoke_vscale62), ycomp(smoke_vscale62), zcomp(smoke_vscale62), 1)) + 0.25 * abs(smoke_snoise5(xcomp(smoke_vscale63), ycomp(smoke_vscale63), zcomp(smoke_vscale63), 2));
    point smoke_vscale65 = smoke_vadd61 * 8;
    point smoke_vscale66 = smoke_vadd61 * 16;
    float smoke_mul67 = 0.9 * (smoke_add64 + 0.125 * abs(smoke_snoise5(xcomp(smoke_vscale65), ycomp(smoke_vscale65), zcomp(smoke_vscale65), 3)) + 0.0625 * abs(smoke_snoise5(xcomp(smoke_vscale66), ycomp(smoke_vscale66), zcomp(smoke_vscale66), 4)));
    float smoke_value = smoothstep(0.15, 1.1, smoke_mul67);
    P = P + Km * (smoke_value - 0.5) * normalize(N);
    N = calculatenormal(P);
}
