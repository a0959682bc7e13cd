/* texanim OSL include planet (exact mode: the reference noise): generated, do not edit.
 * #include it in a shader, then call
 *   float planet_value(point P, float ntime, ...)  the texture value
 *   color planet_color(point P, float ntime, ...)  its linear colour
 * with ntime the normalised time in [0,1] and P in the texture's space
 * (e.g. transform("object", P)); the exposed parameters follow ntime. Every
 * name starts with planet_. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
float planet_perm0(float planet_v6)
{
    float planet_imod7 = planet_v6 - 289.0 * floor((planet_v6 + 0.5) / 289.0);
    float planet_mul8 = (34.0 * planet_imod7 + 10.0) * planet_imod7;
    return planet_mul8 - 289.0 * floor((planet_mul8 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
float planet_fade1(float planet_t10)
{
    return planet_t10 * planet_t10 * planet_t10 * (planet_t10 * (planet_t10 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
float planet_lerp2(float planet_t12, float planet_a13, float planet_b14)
{
    return planet_a13 + planet_t12 * (planet_b14 - planet_a13);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
float planet_cell3(float planet_v16, float planet_sm17)
{
    float planet_add18 = floor(planet_v16) + planet_sm17;
    float planet_sub19 = planet_add18 - 289.0 * floor(planet_add18 * 0.0034602076124567475);
    float planet_sellt20 = planet_sub19 < 0.0 ? planet_sub19 + 289.0 : planet_sub19;
    return planet_sellt20 < 288.5 ? planet_sellt20 : planet_sellt20 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
float planet_grad4(float planet_h22, float planet_x23, float planet_y24, float planet_z25)
{
    float planet_imod26 = planet_h22 - 16.0 * floor((planet_h22 + 0.5) / 16.0);
    float planet_imod27 = planet_imod26 - 2.0 * floor((planet_imod26 + 0.5) / 2.0);
    float planet_sellt28 = planet_imod26 < 7.5 ? planet_x23 : planet_y24;
    float planet_floor29 = floor(planet_imod26 * 0.5);
    float planet_sellt30 = planet_imod26 < 3.5 ? planet_y24 : (planet_imod26 < 11.5 ? planet_z25 : (planet_imod27 < 0.5 ? planet_x23 : planet_z25));
    return (planet_imod27 < 0.5 ? planet_sellt28 : -planet_sellt28) + (planet_floor29 - 2.0 * floor((planet_floor29 + 0.5) / 2.0) < 0.5 ? planet_sellt30 : -planet_sellt30);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
float planet_snoise5(float planet_x32, float planet_y33, float planet_z34, float planet_sm35)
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
    float planet_add46 = planet_perm0(planet_cell41 + 1.0) + planet_cell42;
    float planet_add47 = planet_perm0(planet_add46) + planet_cell44;
    float planet_sub48 = planet_sub39 - 1.0;
    float planet_add49 = planet_perm0(planet_add43 + 1.0) + planet_cell44;
    float planet_sub50 = planet_sub37 - 1.0;
    float planet_add51 = planet_perm0(planet_add46 + 1.0) + planet_cell44;
    float planet_sub52 = planet_sub36 - 1.0;
    float planet_lerp53 = planet_lerp2(planet_fade38, planet_lerp2(planet_fade40, planet_grad4(planet_perm0(planet_add45 + 1.0), planet_sub39, planet_sub37, planet_sub52), planet_grad4(planet_perm0(planet_add47 + 1.0), planet_sub48, planet_sub37, planet_sub52)), planet_lerp2(planet_fade40, planet_grad4(planet_perm0(planet_add49 + 1.0), planet_sub39, planet_sub50, planet_sub52), planet_grad4(planet_perm0(planet_add51 + 1.0), planet_sub48, planet_sub50, planet_sub52)));
    return 0.96 * planet_lerp2(planet_fade1(planet_sub36), planet_lerp2(planet_fade38, planet_lerp2(planet_fade40, planet_grad4(planet_perm0(planet_add45), planet_sub39, planet_sub37, planet_sub36), planet_grad4(planet_perm0(planet_add47), planet_sub48, planet_sub37, planet_sub36)), planet_lerp2(planet_fade40, planet_grad4(planet_perm0(planet_add49), planet_sub39, planet_sub50, planet_sub36), planet_grad4(planet_perm0(planet_add51), planet_sub48, planet_sub50, planet_sub36))), planet_lerp53);
}

float planet_value(
    point planet_P,
    float ntime)
{
    float planet_clamp58 = min(max(ntime, 0.0), 1.0);
    point planet_vadd59 = planet_P * 1.5 + point(0.3, 0.1, 0.7);
    float planet_add60 = 0.5 + 0.2 * planet_clamp58;
    point planet_vscale61 = planet_vadd59 * 2.0;
    float planet_mul62 = planet_add60 * planet_add60;
    point planet_vscale63 = planet_vadd59 * 4.0;
    float planet_add64 = planet_snoise5(planet_vadd59[0], planet_vadd59[1], planet_vadd59[2], 0.0) + planet_add60 * planet_snoise5(planet_vscale61[0], planet_vscale61[1], planet_vscale61[2], 1.0) + planet_mul62 * planet_snoise5(planet_vscale63[0], planet_vscale63[1], planet_vscale63[2], 2.0);
    float planet_mul65 = planet_mul62 * planet_add60;
    point planet_vscale66 = planet_vadd59 * 8.0;
    float planet_mul67 = planet_mul65 * planet_add60;
    point planet_vscale68 = planet_vadd59 * 16.0;
    float planet_mul69 = planet_mul67 * planet_add60;
    point planet_vscale70 = planet_vadd59 * 32.0;
    float planet_add71 = planet_add64 + planet_mul65 * planet_snoise5(planet_vscale66[0], planet_vscale66[1], planet_vscale66[2], 3.0) + planet_mul67 * planet_snoise5(planet_vscale68[0], planet_vscale68[1], planet_vscale68[2], 4.0) + planet_mul69 * planet_snoise5(planet_vscale70[0], planet_vscale70[1], planet_vscale70[2], 5.0);
    float planet_mul72 = planet_mul69 * planet_add60;
    point planet_vscale73 = planet_vadd59 * 64.0;
    point planet_vscale74 = planet_vadd59 * 128.0;
    float planet_mul75 = 0.5 * (2.5 + (-1.25) * pow(planet_clamp58, 2.0)) * (planet_add71 + planet_mul72 * planet_snoise5(planet_vscale73[0], planet_vscale73[1], planet_vscale73[2], 6.0) + planet_mul72 * planet_add60 * planet_snoise5(planet_vscale74[0], planet_vscale74[1], planet_vscale74[2], 7.0));
    float planet_v55 = 0.5 + planet_mul75;
    return planet_v55;
}

color planet_color(
    point planet_P,
    float ntime)
{
    float planet_clamp77 = min(max(ntime, 0.0), 1.0);
    point planet_vadd78 = planet_P * 1.5 + point(0.3, 0.1, 0.7);
    float planet_add79 = 0.5 + 0.2 * planet_clamp77;
    point planet_vscale80 = planet_vadd78 * 2.0;
    float planet_mul81 = planet_add79 * planet_add79;
    point planet_vscale82 = planet_vadd78 * 4.0;
    float planet_add83 = planet_snoise5(planet_vadd78[0], planet_vadd78[1], planet_vadd78[2], 0.0) + planet_add79 * planet_snoise5(planet_vscale80[0], planet_vscale80[1], planet_vscale80[2], 1.0) + planet_mul81 * planet_snoise5(planet_vscale82[0], planet_vscale82[1], planet_vscale82[2], 2.0);
    float planet_mul84 = planet_mul81 * planet_add79;
    point planet_vscale85 = planet_vadd78 * 8.0;
    float planet_mul86 = planet_mul84 * planet_add79;
    point planet_vscale87 = planet_vadd78 * 16.0;
    float planet_mul88 = planet_mul86 * planet_add79;
    point planet_vscale89 = planet_vadd78 * 32.0;
    float planet_add90 = planet_add83 + planet_mul84 * planet_snoise5(planet_vscale85[0], planet_vscale85[1], planet_vscale85[2], 3.0) + planet_mul86 * planet_snoise5(planet_vscale87[0], planet_vscale87[1], planet_vscale87[2], 4.0) + planet_mul88 * planet_snoise5(planet_vscale89[0], planet_vscale89[1], planet_vscale89[2], 5.0);
    float planet_mul91 = planet_mul88 * planet_add79;
    point planet_vscale92 = planet_vadd78 * 64.0;
    point planet_vscale93 = planet_vadd78 * 128.0;
    float planet_mul94 = 0.5 * (2.5 + (-1.25) * pow(planet_clamp77, 2.0)) * (planet_add90 + planet_mul91 * planet_snoise5(planet_vscale92[0], planet_vscale92[1], planet_vscale92[2], 6.0) + planet_mul91 * planet_add79 * planet_snoise5(planet_vscale93[0], planet_vscale93[1], planet_vscale93[2], 7.0));
    float planet_mul95 = 8.0 * min(max(0.5 + planet_mul94, 0.0), 1.0);
    float planet_min96 = min(floor(planet_mul95), 7.0);
    point planet_vsellt97 = planet_min96 < 4.0 ? (planet_min96 < 2.0 ? (planet_min96 < 1.0 ? point(0.01, 0.02, 0.15) : point(0.01, 0.06, 0.3)) : (planet_min96 < 3.0 ? point(0.02, 0.15, 0.45) : point(0.08, 0.35, 0.6))) : (planet_min96 < 6.0 ? (planet_min96 < 5.0 ? point(0.76, 0.7, 0.45) : point(0.15, 0.45, 0.1)) : (planet_min96 < 7.0 ? point(0.05, 0.28, 0.05) : point(0.4, 0.3, 0.2)));
    point planet_rgb56 = (planet_vsellt97 * (-1.0) + (planet_min96 < 4.0 ? (planet_min96 < 2.0 ? (planet_min96 < 1.0 ? point(0.01, 0.06, 0.3) : point(0.02, 0.15, 0.45)) : (planet_min96 < 3.0 ? point(0.08, 0.35, 0.6) : point(0.76, 0.7, 0.45))) : (planet_min96 < 6.0 ? (planet_min96 < 5.0 ? point(0.15, 0.45, 0.1) : point(0.05, 0.28, 0.05)) : (planet_min96 < 7.0 ? point(0.4, 0.3, 0.2) : point(0.95, 0.95, 0.95))))) * (planet_mul95 - planet_min96) + planet_vsellt97;
    color planet_c57 = color(planet_rgb56[0], planet_rgb56[1], planet_rgb56[2]);
    return planet_c57;
}

