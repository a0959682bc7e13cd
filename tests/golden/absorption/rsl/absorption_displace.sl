/* texanim displacement shader (exact mode: the reference noise): generated, do not edit.
 * ntime is the normalised time in [0,1]; IR vectors are points. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
float absorption_t_perm0(float absorption_t_v6)
{
    float absorption_t_imod7 = absorption_t_v6 - 289 * floor((absorption_t_v6 + 0.5) / 289);
    float absorption_t_mul8 = (34 * absorption_t_imod7 + 10) * absorption_t_imod7;
    return absorption_t_mul8 - 289 * floor((absorption_t_mul8 + 0.5) / 289);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
float absorption_t_fade1(float absorption_t_t10)
{
    return absorption_t_t10 * absorption_t_t10 * absorption_t_t10 * (absorption_t_t10 * (absorption_t_t10 * 6 - 15) + 10);
}

/* a + t (b - a) */
float absorption_t_lerp2(float absorption_t_t12; float absorption_t_a13; float absorption_t_b14)
{
    return absorption_t_a13 + absorption_t_t12 * (absorption_t_b14 - absorption_t_a13);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
float absorption_t_cell3(float absorption_t_v16; float absorption_t_sm17)
{
    float absorption_t_add18 = floor(absorption_t_v16) + absorption_t_sm17;
    float absorption_t_sub19 = absorption_t_add18 - 289 * floor(absorption_t_add18 * 0.0034602076124567475);
    float absorption_t_sellt20 = absorption_t_sub19 < 0 ? absorption_t_sub19 + 289 : absorption_t_sub19;
    return absorption_t_sellt20 < 288.5 ? absorption_t_sellt20 : absorption_t_sellt20 - 289;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
float absorption_t_grad4(float absorption_t_h22; float absorption_t_x23; float absorption_t_y24; float absorption_t_z25)
{
    float absorption_t_imod26 = absorption_t_h22 - 16 * floor((absorption_t_h22 + 0.5) / 16);
    float absorption_t_imod27 = absorption_t_imod26 - 2 * floor((absorption_t_imod26 + 0.5) / 2);
    float absorption_t_sellt28 = absorption_t_imod26 < 7.5 ? absorption_t_x23 : absorption_t_y24;
    float absorption_t_floor29 = floor(absorption_t_imod26 * 0.5);
    float absorption_t_sellt30 = absorption_t_imod26 < 3.5 ? absorption_t_y24 : (absorption_t_imod26 < 11.5 ? absorption_t_z25 : (absorption_t_imod27 < 0.5 ? absorption_t_x23 : absorption_t_z25));
    return (absorption_t_imod27 < 0.5 ? absorption_t_sellt28 : -absorption_t_sellt28) + (absorption_t_floor29 - 2 * floor((absorption_t_floor29 + 0.5) / 2) < 0.5 ? absorption_t_sellt30 : -absorption_t_sellt30);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
float absorption_t_snoise5(float absorption_t_x32; float absorption_t_y33; float absorption_t_z34; float absorption_t_sm35)
{
    float absorption_t_sub36 = absorption_t_z34 - floor(absorption_t_z34);
    float absorption_t_sub37 = absorption_t_y33 - floor(absorption_t_y33);
    float absorption_t_fade38 = absorption_t_fade1(absorption_t_sub37);
    float absorption_t_sub39 = absorption_t_x32 - floor(absorption_t_x32);
    float absorption_t_fade40 = absorption_t_fade1(absorption_t_sub39);
    float absorption_t_cell41 = absorption_t_cell3(absorption_t_x32, absorption_t_sm35);
    float absorption_t_cell42 = absorption_t_cell3(absorption_t_y33, absorption_t_sm35);
    float absorption_t_add43 = absorption_t_perm0(absorption_t_cell41) + absorption_t_cell42;
    float absorption_t_cell44 = absorption_t_cell3(absorption_t_z34, absorption_t_sm35);
    float absorption_t_add45 = absorption_t_perm0(absorption_t_add43) + absorption_t_cell44;
    float absorption_t_add46 = absorption_t_perm0(absorption_t_cell41 + 1) + absorption_t_cell42;
    float absorption_t_add47 = absorption_t_perm0(absorption_t_add46) + absorption_t_cell44;
    float absorption_t_sub48 = absorption_t_sub39 - 1;
    float absorption_t_add49 = absorption_t_perm0(absorption_t_add43 + 1) + absorption_t_cell44;
    float absorption_t_sub50 = absorption_t_sub37 - 1;
    float absorption_t_add51 = absorption_t_perm0(absorption_t_add46 + 1) + absorption_t_cell44;
    float absorption_t_sub52 = absorption_t_sub36 - 1;
    float absorption_t_lerp53 = absorption_t_lerp2(absorption_t_fade38, absorption_t_lerp2(absorption_t_fade40, absorption_t_grad4(absorption_t_perm0(absorption_t_add45 + 1), absorption_t_sub39, absorption_t_sub37, absorption_t_sub52), absorption_t_grad4(absorption_t_perm0(absorption_t_add47 + 1), absorption_t_sub48, absorption_t_sub37, absorption_t_sub52)), absorption_t_lerp2(absorption_t_fade40, absorption_t_grad4(absorption_t_perm0(absorption_t_add49 + 1), absorption_t_sub39, absorption_t_sub50, absorption_t_sub52), absorption_t_grad4(absorption_t_perm0(absorption_t_add51 + 1), absorption_t_sub48, absorption_t_sub50, absorption_t_sub52)));
    return 0.96 * absorption_t_lerp2(absorption_t_fade1(absorption_t_sub36), absorption_t_lerp2(absorption_t_fade38, absorption_t_lerp2(absorption_t_fade40, absorption_t_grad4(absorption_t_perm0(absorption_t_add45), absorption_t_sub39, absorption_t_sub37, absorption_t_sub36), absorption_t_grad4(absorption_t_perm0(absorption_t_add47), absorption_t_sub48, absorption_t_sub37, absorption_t_sub36)), absorption_t_lerp2(absorption_t_fade40, absorption_t_grad4(absorption_t_perm0(absorption_t_add49), absorption_t_sub39, absorption_t_sub50, absorption_t_sub36), absorption_t_grad4(absorption_t_perm0(absorption_t_add51), absorption_t_sub48, absorption_t_sub50, absorption_t_sub36))), absorption_t_lerp53);
}

displacement absorption_t_displace(
    float ntime = 0;
    float Km = 0.1)
{
    point absorption_t_P = transform("shader", P);
    point absorption_t_vadd55 = absorption_t_P * 3 + point(0.2, 0.4, 0.37);
    point absorption_t_vscale56 = absorption_t_vadd55 * 2;
    point absorption_t_vscale57 = absorption_t_vadd55 * 4;
    float absorption_t_add58 = absorption_t_snoise5(xcomp(absorption_t_vadd55), ycomp(absorption_t_vadd55), zcomp(absorption_t_vadd55), 0) + 0.5 * absorption_t_snoise5(xcomp(absorption_t_vscale56), ycomp(absorption_t_vscale56), zcomp(absorption_t_vscale56), 1) + 0.25 * absorption_t_snoise5(xcomp(absorption_t_vscale57), ycomp(absorption_t_vscale57), zcomp(absorption_t_vscale57), 2);
    point absorption_t_vscale59 = absorption_t_vadd55 * 8;
    point absorption_t_vscale60 = absorption_t_vadd55 * 16;
    point absorption_t_vscale61 = absorption_t_vadd55 * 32;
    float absorption_t_add62 = absorption_t_add58 + 0.125 * absorption_t_snoise5(xcomp(absorption_t_vscale59), ycomp(absorption_t_vscale59), zcomp(absorption_t_vscale59), 3) + 0.0625 * absorption_t_snoise5(xcomp(absorption_t_vscale60), ycomp(absorption_t_vscale60), zcomp(absorption_t_vscale60), 4) + 0.03125 * absorption_t_snoise5(xcomp(absorption_t_vscale61), ycomp(absorption_t_vscale61), zcomp(absorption_t_vscale61), 5);
    float absorption_t_value = 0.5 + 0.7 * absorption_t_add62;
    P = P + Km * (absorption_t_value - 0.5) * normalize(N);
    N = calculatenormal(P);
}
