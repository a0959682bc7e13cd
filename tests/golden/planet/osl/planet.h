/* texanim OSL include ta (exact mode: the reference noise): generated, do not edit.
 * #include it in a shader, then call
 *   float ta_value(point P, float ntime, ...)  the texture value
 *   color ta_color(point P, float ntime, ...)  its linear colour
 * with ntime the normalised time in [0,1] and P in the texture's space
 * (e.g. transform("object", P)); the exposed parameters follow ntime. Every
 * name starts with ta_. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
float ta_perm0(float ta_v6)
{
    float ta_imod7 = ta_v6 - 289.0 * floor((ta_v6 + 0.5) / 289.0);
    float ta_mul8 = (34.0 * ta_imod7 + 10.0) * ta_imod7;
    return ta_mul8 - 289.0 * floor((ta_mul8 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
float ta_fade1(float ta_t10)
{
    return ta_t10 * ta_t10 * ta_t10 * (ta_t10 * (ta_t10 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
float ta_lerp2(float ta_t12, float ta_a13, float ta_b14)
{
    return ta_a13 + ta_t12 * (ta_b14 - ta_a13);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
float ta_cell3(float ta_v16, float ta_sm17)
{
    float ta_add18 = floor(ta_v16) + ta_sm17;
    float ta_sub19 = ta_add18 - 289.0 * floor(ta_add18 * 0.0034602076124567475);
    float ta_sellt20 = ta_sub19 < 0.0 ? ta_sub19 + 289.0 : ta_sub19;
    return ta_sellt20 < 288.5 ? ta_sellt20 : ta_sellt20 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
float ta_grad4(float ta_h22, float ta_x23, float ta_y24, float ta_z25)
{
    float ta_imod26 = ta_h22 - 16.0 * floor((ta_h22 + 0.5) / 16.0);
    float ta_imod27 = ta_imod26 - 2.0 * floor((ta_imod26 + 0.5) / 2.0);
    float ta_sellt28 = ta_imod26 < 7.5 ? ta_x23 : ta_y24;
    float ta_floor29 = floor(ta_imod26 * 0.5);
    float ta_sellt30 = ta_imod26 < 3.5 ? ta_y24 : (ta_imod26 < 11.5 ? ta_z25 : (ta_imod27 < 0.5 ? ta_x23 : ta_z25));
    return (ta_imod27 < 0.5 ? ta_sellt28 : -ta_sellt28) + (ta_floor29 - 2.0 * floor((ta_floor29 + 0.5) / 2.0) < 0.5 ? ta_sellt30 : -ta_sellt30);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
float ta_snoise5(float ta_x32, float ta_y33, float ta_z34, float ta_sm35)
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
    float ta_add46 = ta_perm0(ta_cell41 + 1.0) + ta_cell42;
    float ta_add47 = ta_perm0(ta_add46) + ta_cell44;
    float ta_sub48 = ta_sub39 - 1.0;
    float ta_add49 = ta_perm0(ta_add43 + 1.0) + ta_cell44;
    float ta_sub50 = ta_sub37 - 1.0;
    float ta_add51 = ta_perm0(ta_add46 + 1.0) + ta_cell44;
    float ta_sub52 = ta_sub36 - 1.0;
    float ta_lerp53 = ta_lerp2(ta_fade38, ta_lerp2(ta_fade40, ta_grad4(ta_perm0(ta_add45 + 1.0), ta_sub39, ta_sub37, ta_sub52), ta_grad4(ta_perm0(ta_add47 + 1.0), ta_sub48, ta_sub37, ta_sub52)), ta_lerp2(ta_fade40, ta_grad4(ta_perm0(ta_add49 + 1.0), ta_sub39, ta_sub50, ta_sub52), ta_grad4(ta_perm0(ta_add51 + 1.0), ta_sub48, ta_sub50, ta_sub52)));
    return 0.96 * ta_lerp2(ta_fade1(ta_sub36), ta_lerp2(ta_fade38, ta_lerp2(ta_fade40, ta_grad4(ta_perm0(ta_add45), ta_sub39, ta_sub37, ta_sub36), ta_grad4(ta_perm0(ta_add47), ta_sub48, ta_sub37, ta_sub36)), ta_lerp2(ta_fade40, ta_grad4(ta_perm0(ta_add49), ta_sub39, ta_sub50, ta_sub36), ta_grad4(ta_perm0(ta_add51), ta_sub48, ta_sub50, ta_sub36))), ta_lerp53);
}

float ta_value(
    point ta_P,
    float ntime)
{
    float ta_clamp58 = min(max(ntime, 0.0), 1.0);
    point ta_vadd59 = ta_P * 1.5 + point(0.3, 0.1, 0.7);
    float ta_add60 = 0.5 + 0.2 * ta_clamp58;
    point ta_vscale61 = ta_vadd59 * 2.0;
    float ta_mul62 = ta_add60 * ta_add60;
    point ta_vscale63 = ta_vadd59 * 4.0;
    float ta_add64 = ta_snoise5(ta_vadd59[0], ta_vadd59[1], ta_vadd59[2], 0.0) + ta_add60 * ta_snoise5(ta_vscale61[0], ta_vscale61[1], ta_vscale61[2], 1.0) + ta_mul62 * ta_snoise5(ta_vscale63[0], ta_vscale63[1], ta_vscale63[2], 2.0);
    float ta_mul65 = ta_mul62 * ta_add60;
    point ta_vscale66 = ta_vadd59 * 8.0;
    float ta_mul67 = ta_mul65 * ta_add60;
    point ta_vscale68 = ta_vadd59 * 16.0;
    float ta_mul69 = ta_mul67 * ta_add60;
    point ta_vscale70 = ta_vadd59 * 32.0;
    float ta_add71 = ta_add64 + ta_mul65 * ta_snoise5(ta_vscale66[0], ta_vscale66[1], ta_vscale66[2], 3.0) + ta_mul67 * ta_snoise5(ta_vscale68[0], ta_vscale68[1], ta_vscale68[2], 4.0) + ta_mul69 * ta_snoise5(ta_vscale70[0], ta_vscale70[1], ta_vscale70[2], 5.0);
    float ta_mul72 = ta_mul69 * ta_add60;
    point ta_vscale73 = ta_vadd59 * 64.0;
    point ta_vscale74 = ta_vadd59 * 128.0;
    float ta_mul75 = 0.5 * (2.5 + (-1.25) * pow(ta_clamp58, 2.0)) * (ta_add71 + ta_mul72 * ta_snoise5(ta_vscale73[0], ta_vscale73[1], ta_vscale73[2], 6.0) + ta_mul72 * ta_add60 * ta_snoise5(ta_vscale74[0], ta_vscale74[1], ta_vscale74[2], 7.0));
    float ta_v55 = 0.5 + ta_mul75;
    return ta_v55;
}

color ta_color(
    point ta_P,
    float ntime)
{
    float ta_clamp77 = min(max(ntime, 0.0), 1.0);
    point ta_vadd78 = ta_P * 1.5 + point(0.3, 0.1, 0.7);
    float ta_add79 = 0.5 + 0.2 * ta_clamp77;
    point ta_vscale80 = ta_vadd78 * 2.0;
    float ta_mul81 = ta_add79 * ta_add79;
    point ta_vscale82 = ta_vadd78 * 4.0;
    float ta_add83 = ta_snoise5(ta_vadd78[0], ta_vadd78[1], ta_vadd78[2], 0.0) + ta_add79 * ta_snoise5(ta_vscale80[0], ta_vscale80[1], ta_vscale80[2], 1.0) + ta_mul81 * ta_snoise5(ta_vscale82[0], ta_vscale82[1], ta_vscale82[2], 2.0);
    float ta_mul84 = ta_mul81 * ta_add79;
    point ta_vscale85 = ta_vadd78 * 8.0;
    float ta_mul86 = ta_mul84 * ta_add79;
    point ta_vscale87 = ta_vadd78 * 16.0;
    float ta_mul88 = ta_mul86 * ta_add79;
    point ta_vscale89 = ta_vadd78 * 32.0;
    float ta_add90 = ta_add83 + ta_mul84 * ta_snoise5(ta_vscale85[0], ta_vscale85[1], ta_vscale85[2], 3.0) + ta_mul86 * ta_snoise5(ta_vscale87[0], ta_vscale87[1], ta_vscale87[2], 4.0) + ta_mul88 * ta_snoise5(ta_vscale89[0], ta_vscale89[1], ta_vscale89[2], 5.0);
    float ta_mul91 = ta_mul88 * ta_add79;
    point ta_vscale92 = ta_vadd78 * 64.0;
    point ta_vscale93 = ta_vadd78 * 128.0;
    float ta_mul94 = 0.5 * (2.5 + (-1.25) * pow(ta_clamp77, 2.0)) * (ta_add90 + ta_mul91 * ta_snoise5(ta_vscale92[0], ta_vscale92[1], ta_vscale92[2], 6.0) + ta_mul91 * ta_add79 * ta_snoise5(ta_vscale93[0], ta_vscale93[1], ta_vscale93[2], 7.0));
    float ta_mul95 = 8.0 * min(max(0.5 + ta_mul94, 0.0), 1.0);
    float ta_min96 = min(floor(ta_mul95), 7.0);
    point ta_vsellt97 = ta_min96 < 4.0 ? (ta_min96 < 2.0 ? (ta_min96 < 1.0 ? point(0.01, 0.02, 0.15) : point(0.01, 0.06, 0.3)) : (ta_min96 < 3.0 ? point(0.02, 0.15, 0.45) : point(0.08, 0.35, 0.6))) : (ta_min96 < 6.0 ? (ta_min96 < 5.0 ? point(0.76, 0.7, 0.45) : point(0.15, 0.45, 0.1)) : (ta_min96 < 7.0 ? point(0.05, 0.28, 0.05) : point(0.4, 0.3, 0.2)));
    point ta_rgb56 = (ta_vsellt97 * (-1.0) + (ta_min96 < 4.0 ? (ta_min96 < 2.0 ? (ta_min96 < 1.0 ? point(0.01, 0.06, 0.3) : point(0.02, 0.15, 0.45)) : (ta_min96 < 3.0 ? point(0.08, 0.35, 0.6) : point(0.76, 0.7, 0.45))) : (ta_min96 < 6.0 ? (ta_min96 < 5.0 ? point(0.15, 0.45, 0.1) : point(0.05, 0.28, 0.05)) : (ta_min96 < 7.0 ? point(0.4, 0.3, 0.2) : point(0.95, 0.95, 0.95))))) * (ta_mul95 - ta_min96) + ta_vsellt97;
    color ta_c57 = color(ta_rgb56[0], ta_rgb56[1], ta_rgb56[2]);
    return ta_c57;
}

