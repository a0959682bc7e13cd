/* texanim displacement shader (exact mode: the reference noise): generated, do not edit.
 * ntime is the normalised time in [0,1]; IR vectors are points. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
float planet_perm0(float planet_v6)
{
    float planet_imod7 = planet_v6 - 289 * floor((planet_v6 + 0.5) / 289);
    float planet_mul8 = (34 * planet_imod7 + 10) * planet_imod7;
    return planet_mul8 - 289 * floor((planet_mul8 + 0.5) / 289);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
float planet_fade1(float planet_t10)
{
    return planet_t10 * planet_t10 * planet_t10 * (planet_t10 * (planet_t10 * 6 - 15) + 10);
}

/* a + t (b - a) */
float planet_lerp2(float planet_t12; float planet_a13; float planet_b14)
{
    return planet_a13 + planet_t12 * (planet_b14 - planet_a13);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
float planet_cell3(float planet_v16; float planet_sm17)
{
    float planet_add18 = floor(planet_v16) + planet_sm17;
    float planet_sub19 = planet_add18 - 289 * floor(planet_add18 * 0.0034602076124567475);
    float planet_sellt20 = planet_sub19 < 0 ? planet_sub19 + 289 : planet_sub19;
    return planet_sellt20 < 288.5 ? planet_sellt20 : planet_sellt20 - 289;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
float planet_grad4(float planet_h22; float planet_x23; float planet_y24; float planet_z25)
{
    float planet_imod26 = planet_h22 - 16 * floor((planet_h22 + 0.5) / 16);
    float planet_imod27 = planet_imod26 - 2 * floor((planet_imod26 + 0.5) / 2);
    float planet_sellt28 = planet_imod26 < 7.5 ? planet_x23 : planet_y24;
    float planet_floor29 = floor(planet_imod26 * 0.5);
    float planet_sellt30 = planet_imod26 < 3.5 ? planet_y24 : (planet_imod26 < 11.5 ? planet_z25 : (planet_imod27 < 0.5 ? planet_x23 : planet_z25));
    return (planet_imod27 < 0.5 ? planet_sellt28 : -planet_sellt28) + (planet_floor29 - 2 * floor((planet_floor29 + 0.5) / 2) < 0.5 ? planet_sellt30 : -planet_sellt30);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
float planet_snoise5(float planet_x32; float planet_y33; float planet_z34; float planet_sm35)
{
    float planet_sub36 = planet_z34 - floor(planet_z34);
    float planet_sub37 = planet_y33 - floor(planet_y33);
    float planet_fade38 = planet_fade1(planet_sub37);
    float planet_sub39 = planet_x32 - floor(planet_x32);
    float planet_fade40 = planet_fade1(planet_sub39);
    float planet_cell41 = planet_cell3(planet_x32, planet_sm35);
    float planet_cell42 = planet_cell3(planet_y33, planet_sm35);
    float planet_add43 = planet_perm0(planet_cell41) + planet_cell42;
    float planet_cell44 = planet_cell3(planet_z34, planet_sm35);
    float planet_add45 = planet_perm0(planet_add43) + planet_cell44;
    float planet_add46 = planet_perm0(planet_cell41 + 1) + planet_cell42;
    float planet_add47 = planet_perm0(planet_add46) + planet_cell44;
    float planet_sub48 = planet_sub39 - 1;
    float planet_add49 = planet_perm0(planet_add43 + 1) + planet_cell44;
    float planet_sub50 = planet_sub37 - 1;
    float planet_add51 = planet_perm0(planet_add46 + 1) + planet_cell44;
    float planet_sub52 = planet_sub36 - 1;
    float planet_lerp53 = planet_lerp2(planet_fade38, planet_lerp2(planet_fade40, planet_grad4(planet_perm0(planet_add45 + 1), planet_sub39, planet_sub37, planet_sub52), planet_grad4(planet_perm0(planet_add47 + 1), planet_sub48, planet_sub37, planet_sub52)), planet_lerp2(planet_fade40, planet_grad4(planet_perm0(planet_add49 + 1), planet_sub39, planet_sub50, planet_sub52), planet_grad4(planet_perm0(planet_add51 + 1), planet_sub48, planet_sub50, planet_sub52)));
    return 0.96 * planet_lerp2(planet_fade1(planet_sub36), planet_lerp2(planet_fade38, planet_lerp2(planet_fade40, planet_grad4(planet_perm0(planet_add45), planet_sub39, planet_sub37, planet_sub36), planet_grad4(planet_perm0(planet_add47), planet_sub48, planet_sub37, planet_sub36)), planet_lerp2(planet_fade40, planet_grad4(planet_perm0(planet_add49), planet_sub39, planet_sub50, planet_sub36), planet_grad4(planet_perm0(planet_add51), planet_sub48, planet_sub50, planet_sub36))), planet_lerp53);
}

displacement planet_displace(
    float ntime = 0;
    float Km = 0.1)
{
    point planet_P = transform("shader", P);
    uniform float planet_clamp55 = min(max(ntime, 0), 1);
    point planet_vadd56 = planet_P * 1.5 + point(0.3, 0.1, 0.7);
    uniform float planet_add57 = 0.5 + 0.2 * planet_clamp55;
    point planet_vscale58 = planet_vadd56 * 2;
    uniform float planet_mul59 = planet_add57 * planet_add57;
    point planet_vscale60 = planet_vadd56 * 4;
    float planet_add61 = planet_snoise5(xcomp(planet_vadd56), ycomp(planet_vadd56), zcomp(planet_vadd56), 0) + planet_add57 * planet_snoise5(xcomp(planet_vscale58), ycomp(planet_vscale58), zcomp(planet_vscale58), 1) + planet_mul59 * planet_snoise5(xcomp(planet_vscale60), ycomp(planet_vscale60), zcomp(planet_vscale60), 2);
    uniform float planet_mul62 = planet_mul59 * planet_add57;
    point planet_vscale63 = planet_vadd56 * 8;
    uniform float planet_mul64 = planet_mul62 * planet_add57;
    point planet_vscale65 = planet_vadd56 * 16;
    uniform float planet_mul66 = planet_mul64 * planet_add57;
    point planet_vscale67 = planet_vadd56 * 32;
    float planet_add68 = planet_add61 + planet_mul62 * planet_snoise5(xcomp(planet_vscale63), ycomp(planet_vscale63), zcomp(planet_vscale63), 3) + planet_mul64 * planet_snoise5(xcomp(planet_vscale65), ycomp(planet_vscale65), zcomp(planet_vscale65), 4) + planet_mul66 * planet_snoise5(xcomp(planet_vscale67), ycomp(planet_vscale67), zcomp(planet_vscale67), 5);
    uniform float planet_mul69 = planet_mul66 * planet_add57;
    point planet_vscale70 = planet_vadd56 * 64;
    point planet_vscale71 = planet_vadd56 * 128;
    float planet_mul72 = 0.5 * (2.5 + (-1.25) * pow(planet_clamp55, 2)) * (planet_add68 + planet_mul69 * planet_snoise5(xcomp(planet_vscale70), ycomp(planet_vscale70), zcomp(planet_vscale70), 6) + planet_mul69 * planet_add57 * planet_snoise5(xcomp(planet_vscale71), ycomp(planet_vscale71), zcomp(planet_vscale71), 7));
    float planet_value = 0.5 + planet_mul72;
    P = P + Km * (planet_value - 0.5) * normalize(N);
    N = calculatenormal(P);
}
