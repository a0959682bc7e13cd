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
    point ta_vadd58 = ta_P * 2.5 + point(0.5, 0.2, 0.37);
    point ta_vscale59 = ta_vadd58 * 2.0;
    point ta_vscale60 = ta_vadd58 * 4.0;
    float ta_add61 = ta_snoise5(ta_vadd58[0], ta_vadd58[1], ta_vadd58[2], 0.0) + 0.5 * ta_snoise5(ta_vscale59[0], ta_vscale59[1], ta_vscale59[2], 1.0) + 0.25 * ta_snoise5(ta_vscale60[0], ta_vscale60[1], ta_vscale60[2], 2.0);
    point ta_vscale62 = ta_vadd58 * 8.0;
    point ta_vscale63 = ta_vadd58 * 16.0;
    point ta_vadd64 = ta_P * 3.0 + point(0.0, 0.0, 0.11);
    point ta_vscale65 = ta_vadd64 * 2.0;
    point ta_vscale66 = ta_vadd64 * 4.0;
    float ta_add67 = abs(ta_snoise5(ta_vadd64[0], ta_vadd64[1], ta_vadd64[2], 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale65[0], ta_vscale65[1], ta_vscale65[2], 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale66[0], ta_vscale66[1], ta_vscale66[2], 2.0));
    point ta_vscale68 = ta_vadd64 * 8.0;
    float ta_add69 = 0.5 + 0.5 * sin(min(max(14.0 * (ta_P[0] * 0.0 + ta_P[1] * 1.0 + ta_P[2] * 0.0 + 0.3 * (ta_add67 + 0.125 * abs(ta_snoise5(ta_vscale68[0], ta_vscale68[1], ta_vscale68[2], 3.0)))), (-1e+15)), 1e+15));
    float ta_add70 = 0.5 + 0.6 * (ta_add61 + 0.125 * ta_snoise5(ta_vscale62[0], ta_vscale62[1], ta_vscale62[2], 3.0) + 0.0625 * ta_snoise5(ta_vscale63[0], ta_vscale63[1], ta_vscale63[2], 4.0)) + 0.3 * ta_add69;
    float ta_v55 = 0.77 * ta_add70;
    return ta_v55;
}

color ta_color(
    point ta_P,
    float ntime)
{
    point ta_vadd72 = ta_P * 2.5 + point(0.5, 0.2, 0.37);
    point ta_vscale73 = ta_vadd72 * 2.0;
    point ta_vscale74 = ta_vadd72 * 4.0;
    float ta_add75 = ta_snoise5(ta_vadd72[0], ta_vadd72[1], ta_vadd72[2], 0.0) + 0.5 * ta_snoise5(ta_vscale73[0], ta_vscale73[1], ta_vscale73[2], 1.0) + 0.25 * ta_snoise5(ta_vscale74[0], ta_vscale74[1], ta_vscale74[2], 2.0);
    point ta_vscale76 = ta_vadd72 * 8.0;
    point ta_vscale77 = ta_vadd72 * 16.0;
    point ta_vadd78 = ta_P * 3.0 + point(0.0, 0.0, 0.11);
    point ta_vscale79 = ta_vadd78 * 2.0;
    point ta_vscale80 = ta_vadd78 * 4.0;
    float ta_add81 = abs(ta_snoise5(ta_vadd78[0], ta_vadd78[1], ta_vadd78[2], 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale79[0], ta_vscale79[1], ta_vscale79[2], 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale80[0], ta_vscale80[1], ta_vscale80[2], 2.0));
    point ta_vscale82 = ta_vadd78 * 8.0;
    float ta_add83 = 0.5 + 0.5 * sin(min(max(14.0 * (ta_P[0] * 0.0 + ta_P[1] * 1.0 + ta_P[2] * 0.0 + 0.3 * (ta_add81 + 0.125 * abs(ta_snoise5(ta_vscale82[0], ta_vscale82[1], ta_vscale82[2], 3.0)))), (-1e+15)), 1e+15));
    float ta_add84 = 0.5 + 0.6 * (ta_add75 + 0.125 * ta_snoise5(ta_vscale76[0], ta_vscale76[1], ta_vscale76[2], 3.0) + 0.0625 * ta_snoise5(ta_vscale77[0], ta_vscale77[1], ta_vscale77[2], 4.0)) + 0.3 * ta_add83;
    float ta_mul85 = 3.0 * min(max(0.77 * ta_add84, 0.0), 1.0);
    float ta_min86 = min(floor(ta_mul85), 2.0);
    float ta_mul87 = min(max(ntime, 0.0), 1.0) * 2.0;
    float ta_clamp88 = min(max(floor(ta_mul87), 0.0), 1.0);
    float ta_sub89 = ta_mul87 - ta_clamp88;
    point ta_vmix90 = point(ta_clamp88 < 0.5 ? 0.3 : 0.75, ta_clamp88 < 0.5 ? 0.55 : 0.65, ta_clamp88 < 0.5 ? 0.1 : 0.1) * (1 - ta_sub89) + point(ta_clamp88 < 0.5 ? 0.75 : 0.6, ta_clamp88 < 0.5 ? 0.65 : 0.05, ta_clamp88 < 0.5 ? 0.1 : 0.03) * ta_sub89;
    point ta_vmix91 = point(ta_clamp88 < 0.5 ? 0.45 : 0.85, ta_clamp88 < 0.5 ? 0.7 : 0.75, ta_clamp88 < 0.5 ? 0.15 : 0.2) * (1 - ta_sub89) + point(ta_clamp88 < 0.5 ? 0.85 : 0.8, ta_clamp88 < 0.5 ? 0.75 : 0.15, ta_clamp88 < 0.5 ? 0.2 : 0.05) * ta_sub89;
    point ta_vsellt92 = ta_min86 < 1.0 ? point(ta_clamp88 < 0.5 ? 0.15 : 0.5, ta_clamp88 < 0.5 ? 0.35 : 0.45, ta_clamp88 < 0.5 ? 0.05 : 0.05) * (1 - ta_sub89) + point(ta_clamp88 < 0.5 ? 0.5 : 0.35, ta_clamp88 < 0.5 ? 0.45 : 0.02, ta_clamp88 < 0.5 ? 0.05 : 0.02) * ta_sub89 : (ta_min86 < 2.0 ? ta_vmix90 : ta_vmix91);
    point ta_vscale93 = (ta_vsellt92 * (-1.0) + (ta_min86 < 1.0 ? ta_vmix90 : (ta_min86 < 2.0 ? ta_vmix91 : point(ta_clamp88 < 0.5 ? 0.6 : 0.9, ta_clamp88 < 0.5 ? 0.8 : 0.85, ta_clamp88 < 0.5 ? 0.3 : 0.4) * (1 - ta_sub89) + point(ta_clamp88 < 0.5 ? 0.9 : 0.9, ta_clamp88 < 0.5 ? 0.85 : 0.45, ta_clamp88 < 0.5 ? 0.4 : 0.2) * ta_sub89))) * (ta_mul85 - ta_min86);
    point ta_rgb56 = ta_vscale93 + ta_vsellt92;
    color ta_c57 = color(ta_rgb56[0], ta_rgb56[1], ta_rgb56[2]);
    return ta_c57;
}

