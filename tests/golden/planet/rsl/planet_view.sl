/* texanim view shader (exact mode: the reference noise): generated, do not edit.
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

surface planet_view(
    float ntime = 0)
{
    /* The reference camera: orthographic, down -z from z = 4 onto the sphere of radius 1.
     * b^2 - c = r^2 - x^2 - y^2; the nearer root oz - sqrt if it is not
     * behind the origin, else the farther oz + sqrt, else a miss. */
    point planet_w55 = transform("shader", P);
    float planet_x56 = xcomp(planet_w55);
    float planet_y57 = ycomp(planet_w55);
    float planet_disc58 = 1 - (planet_x56 * planet_x56 + planet_y57 * planet_y57);
    float planet_sq59 = sqrt(max(planet_disc58, 0));
    float planet_z60 = 4 < planet_sq59 ? -planet_sq59 : planet_sq59;
    float planet_hit61 = planet_disc58 < 0 ? 0 : (4 + planet_sq59 < 0 ? 0 : 1);
    point planet_P = point(planet_x56, planet_y57, planet_z60);
    float planet_nx62 = xcomp(planet_P) / 1;
    float planet_ny63 = ycomp(planet_P) / 1;
    float planet_nz64 = zcomp(planet_P) / 1;
    uniform float planet_clamp65 = min(max(ntime, 0), 1);
    point planet_vadd66 = planet_P * 1.5 + point(0.3, 0.1, 0.7);
    uniform float planet_add67 = 0.5 + 0.2 * planet_clamp65;
    point planet_vscale68 = planet_vadd66 * 2;
    uniform float planet_mul69 = planet_add67 * planet_add67;
    point planet_vscale70 = planet_vadd66 * 4;
    float planet_add71 = planet_snoise5(xcomp(planet_vadd66), ycomp(planet_vadd66), zcomp(planet_vadd66), 0) + planet_add67 * planet_snoise5(xcomp(planet_vscale68), ycomp(planet_vscale68), zcomp(planet_vscale68), 1) + planet_mul69 * planet_snoise5(xcomp(planet_vscale70), ycomp(planet_vscale70), zcomp(planet_vscale70), 2);
    uniform float planet_mul72 = planet_mul69 * planet_add67;
    point planet_vscale73 = planet_vadd66 * 8;
    uniform float planet_mul74 = planet_mul72 * planet_add67;
    point planet_vscale75 = planet_vadd66 * 16;
    uniform float planet_mul76 = planet_mul74 * planet_add67;
    point planet_vscale77 = planet_vadd66 * 32;
    float planet_add78 = planet_add71 + planet_mul72 * planet_snoise5(xcomp(planet_vscale73), ycomp(planet_vscale73), zcomp(planet_vscale73), 3) + planet_mul74 * planet_snoise5(xcomp(planet_vscale75), ycomp(planet_vscale75), zcomp(planet_vscale75), 4) + planet_mul76 * planet_snoise5(xcomp(planet_vscale77), ycomp(planet_vscale77), zcomp(planet_vscale77), 5);
    uniform float planet_mul79 = planet_mul76 * planet_add67;
    point planet_vscale80 = planet_vadd66 * 64;
    point planet_vscale81 = planet_vadd66 * 128;
    float planet_mul82 = 0.5 * (2.5 + (-1.25) * pow(planet_clamp65, 2)) * (planet_add78 + planet_mul79 * planet_snoise5(xcomp(planet_vscale80), ycomp(planet_vscale80), zcomp(planet_vscale80), 6) + planet_mul79 * planet_add67 * planet_snoise5(xcomp(planet_vscale81), ycomp(planet_vscale81), zcomp(planet_vscale81), 7));
    float planet_mul83 = 8 * min(max(0.5 + planet_mul82, 0), 1);
    float planet_min84 = min(floor(planet_mul83), 7);
    point planet_vsellt85 = planet_min84 < 1 ? point(0.01, 0.02, 0.15) : point(0.01, 0.06, 0.3);
    point planet_vsellt86 = planet_min84 < 3 ? point(0.02, 0.15, 0.45) : point(0.08, 0.35, 0.6);
    point planet_vsellt87 = planet_min84 < 2 ? planet_vsellt85 : planet_vsellt86;
    point planet_vsellt88 = planet_min84 < 5 ? point(0.76, 0.7, 0.45) : point(0.15, 0.45, 0.1);
    point planet_vsellt89 = planet_min84 < 7 ? point(0.05, 0.28, 0.05) : point(0.4, 0.3, 0.2);
    point planet_vsellt90 = planet_min84 < 6 ? planet_vsellt88 : planet_vsellt89;
    point planet_vsellt91 = planet_min84 < 4 ? planet_vsellt87 : planet_vsellt90;
    point planet_vsellt92 = planet_min84 < 1 ? point(0.01, 0.06, 0.3) : point(0.02, 0.15, 0.45);
    point planet_vsellt93 = planet_min84 < 3 ? point(0.08, 0.35, 0.6) : point(0.76, 0.7, 0.45);
    point planet_vsellt94 = planet_min84 < 2 ? planet_vsellt92 : planet_vsellt93;
    point planet_vsellt95 = planet_min84 < 5 ? point(0.15, 0.45, 0.1) : point(0.05, 0.28, 0.05);
    point planet_vsellt96 = planet_min84 < 7 ? point(0.4, 0.3, 0.2) : point(0.95, 0.95, 0.95);
    point planet_vsellt97 = planet_min84 < 6 ? planet_vsellt95 : planet_vsellt96;
    point planet_rgb = (planet_vsellt91 * (-1) + (planet_min84 < 4 ? planet_vsellt94 : planet_vsellt97)) * (planet_mul83 - planet_min84) + planet_vsellt91;
    color planet_color = color(xcomp(planet_rgb), ycomp(planet_rgb), zcomp(planet_rgb));
    Oi = Os;
    if (planet_hit61 > 0.5) {
        /* Lambert: ambient + (1 - ambient) max(0, N . L) */
        Ci = Os * (planet_color * (0.15 + 0.85 * max(0, planet_nx62 * (-0.5773502691896258) + planet_ny63 * 0.5773502691896258 + planet_nz64 * 0.5773502691896258)));
    } else {
        Ci = Os * color(0, 0, 0);
    }
}
