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
    float ta_div58 = ta_P[0] / 0.55;
    float ta_mul59 = 18.84955592153876 * ntime;
    point ta_vadd60 = point(1.0, 0.0, 0.0) * (0.05 * (1.0 - 0.2 * cos(ta_mul59))) + point(0.0, 0.0, 1.0) * (0.05 * (0.0 - 0.2 * sin(ta_mul59))) + point(0.0, (-1.0), 0.0) * -(1.5 * ntime);
    point ta_vsub61 = ta_P - ta_vadd60;
    point ta_vscale62 = ta_vsub61 * 4.0;
    float ta_snoise63 = ta_snoise5(ta_vscale62[0], ta_vscale62[1], ta_vscale62[2], 0.0);
    point ta_vmul64 = (ta_vsub61 + point(ta_snoise63, ta_snoise63, ta_snoise63) * 0.05) * 3.0 * point(1.0, 0.5, 1.0);
    point ta_vscale65 = ta_vmul64 * 2.0;
    point ta_vscale66 = ta_vmul64 * 4.0;
    float ta_add67 = abs(ta_snoise5(ta_vmul64[0], ta_vmul64[1], ta_vmul64[2], 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale65[0], ta_vscale65[1], ta_vscale65[2], 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale66[0], ta_vscale66[1], ta_vscale66[2], 2.0));
    point ta_vscale68 = ta_vmul64 * 8.0;
    point ta_vscale69 = ta_vmul64 * 16.0;
    float ta_mul70 = 0.9 * (ta_add67 + 0.125 * abs(ta_snoise5(ta_vscale68[0], ta_vscale68[1], ta_vscale68[2], 3.0)) + 0.0625 * abs(ta_snoise5(ta_vscale69[0], ta_vscale69[1], ta_vscale69[2], 4.0)));
    float ta_v55 = min(max(1.0 - (ta_P[1] - (-1.0)) / 1.9 - ta_div58 * ta_div58 - ta_mul70, 0.0), 1.0);
    return ta_v55;
}

color ta_color(
    point ta_P,
    float ntime)
{
    float ta_div72 = ta_P[0] / 0.55;
    float ta_mul73 = 18.84955592153876 * ntime;
    point ta_vadd74 = point(1.0, 0.0, 0.0) * (0.05 * (1.0 - 0.2 * cos(ta_mul73))) + point(0.0, 0.0, 1.0) * (0.05 * (0.0 - 0.2 * sin(ta_mul73))) + point(0.0, (-1.0), 0.0) * -(1.5 * ntime);
    point ta_vsub75 = ta_P - ta_vadd74;
    point ta_vscale76 = ta_vsub75 * 4.0;
    float ta_snoise77 = ta_snoise5(ta_vscale76[0], ta_vscale76[1], ta_vscale76[2], 0.0);
    point ta_vmul78 = (ta_vsub75 + point(ta_snoise77, ta_snoise77, ta_snoise77) * 0.05) * 3.0 * point(1.0, 0.5, 1.0);
    point ta_vscale79 = ta_vmul78 * 2.0;
    point ta_vscale80 = ta_vmul78 * 4.0;
    float ta_add81 = abs(ta_snoise5(ta_vmul78[0], ta_vmul78[1], ta_vmul78[2], 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale79[0], ta_vscale79[1], ta_vscale79[2], 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale80[0], ta_vscale80[1], ta_vscale80[2], 2.0));
    point ta_vscale82 = ta_vmul78 * 8.0;
    point ta_vscale83 = ta_vmul78 * 16.0;
    float ta_mul84 = 0.9 * (ta_add81 + 0.125 * abs(ta_snoise5(ta_vscale82[0], ta_vscale82[1], ta_vscale82[2], 3.0)) + 0.0625 * abs(ta_snoise5(ta_vscale83[0], ta_vscale83[1], ta_vscale83[2], 4.0)));
    float ta_mul85 = 5.0 * min(max(min(max(1.0 - (ta_P[1] - (-1.0)) / 1.9 - ta_div72 * ta_div72 - ta_mul84, 0.0), 1.0), 0.0), 1.0);
    float ta_min86 = min(floor(ta_mul85), 4.0);
    point ta_vsellt87 = ta_min86 < 2.0 ? point(0.0, 0.0, 0.0) : (ta_min86 < 3.0 ? point(0.35, 0.02, 0.0) : (ta_min86 < 4.0 ? point(0.85, 0.18, 0.01) : point(1.0, 0.55, 0.08)));
    point ta_vscale88 = ta_vsellt87 * (-0.5);
    point ta_vsellt89 = ta_min86 < 2.0 ? (ta_min86 < 1.0 ? point(0.0, 0.0, 0.0) : point(0.35, 0.02, 0.0)) : (ta_min86 < 3.0 ? point(0.85, 0.18, 0.01) : (ta_min86 < 4.0 ? point(1.0, 0.55, 0.08) : point(1.0, 0.9, 0.45)));
    point ta_vsellt90 = ta_min86 < 2.0 ? (ta_min86 < 1.0 ? point(0.35, 0.02, 0.0) : point(0.85, 0.18, 0.01)) : (ta_min86 < 3.0 ? point(1.0, 0.55, 0.08) : (ta_min86 < 4.0 ? point(1.0, 0.9, 0.45) : point(1.0, 1.0, 0.9)));
    point ta_vsellt91 = ta_min86 < 2.0 ? (ta_min86 < 1.0 ? point(0.85, 0.18, 0.01) : point(1.0, 0.55, 0.08)) : (ta_min86 < 3.0 ? point(1.0, 0.9, 0.45) : point(1.0, 1.0, 0.9));
    float ta_sub92 = ta_mul85 - ta_min86;
    point ta_vscale93 = ((ta_vscale88 + ta_vsellt89 * 1.5 + ta_vsellt90 * (-1.5) + ta_vsellt91 * 0.5) * ta_sub92 + (ta_vsellt87 + ta_vsellt89 * (-2.5) + ta_vsellt90 * 2.0 + ta_vsellt91 * (-0.5))) * ta_sub92;
    point ta_rgb56 = (ta_vscale93 + (ta_vscale88 + ta_vsellt90 * 0.5)) * ta_sub92 + ta_vsellt89;
    color ta_c57 = color(ta_rgb56[0], ta_rgb56[1], ta_rgb56[2]);
    return ta_c57;
}

