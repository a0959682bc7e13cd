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
    float ta_dot58 = ta_P[0] * 1.0 + ta_P[1] * 0.0 + ta_P[2] * 0.0;
    float ta_dot59 = ta_P[0] * 0.0 + ta_P[1] * 1.0 + ta_P[2] * 0.0;
    float ta_div60 = 1.0 / (1.0 + (ta_dot58 * ta_dot58 + ta_dot59 * ta_dot59) / 0.2025);
    float ta_exp61 = exp(0.3 * ntime * ta_div60);
    float ta_mul62 = 9.42477796076938 * ntime * ta_div60;
    float ta_cos63 = cos(ta_mul62);
    float ta_sin64 = sin(ta_mul62);
    point ta_vadd65 = ta_P + (point(1.0, 0.0, 0.0) * (ta_exp61 * (ta_dot58 * ta_cos63 + ta_dot59 * ta_sin64) - ta_dot58) + point(0.0, 1.0, 0.0) * (ta_exp61 * (ta_dot59 * ta_cos63 - ta_dot58 * ta_sin64) - ta_dot59));
    point ta_vadd66 = ta_vadd65 * 2.0 + point(0.0, 0.0, 0.37);
    point ta_vscale67 = ta_vadd66 * 2.0;
    point ta_vscale68 = ta_vadd66 * 4.0;
    float ta_add69 = abs(ta_snoise5(ta_vadd66[0], ta_vadd66[1], ta_vadd66[2], 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale67[0], ta_vscale67[1], ta_vscale67[2], 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale68[0], ta_vscale68[1], ta_vscale68[2], 2.0));
    point ta_vscale70 = ta_vadd66 * 8.0;
    float ta_v55 = 0.5 + 0.5 * sin(min(max(6.0 * (ta_vadd65[0] * 1.0 + ta_vadd65[1] * 0.0 + ta_vadd65[2] * 0.0 + 0.8 * (ta_add69 + 0.125 * abs(ta_snoise5(ta_vscale70[0], ta_vscale70[1], ta_vscale70[2], 3.0)))), (-1e+15)), 1e+15));
    return ta_v55;
}

color ta_color(
    point ta_P,
    float ntime)
{
    float ta_dot72 = ta_P[0] * 1.0 + ta_P[1] * 0.0 + ta_P[2] * 0.0;
    float ta_dot73 = ta_P[0] * 0.0 + ta_P[1] * 1.0 + ta_P[2] * 0.0;
    float ta_div74 = 1.0 / (1.0 + (ta_dot72 * ta_dot72 + ta_dot73 * ta_dot73) / 0.2025);
    float ta_exp75 = exp(0.3 * ntime * ta_div74);
    float ta_mul76 = 9.42477796076938 * ntime * ta_div74;
    float ta_cos77 = cos(ta_mul76);
    float ta_sin78 = sin(ta_mul76);
    point ta_vadd79 = ta_P + (point(1.0, 0.0, 0.0) * (ta_exp75 * (ta_dot72 * ta_cos77 + ta_dot73 * ta_sin78) - ta_dot72) + point(0.0, 1.0, 0.0) * (ta_exp75 * (ta_dot73 * ta_cos77 - ta_dot72 * ta_sin78) - ta_dot73));
    point ta_vadd80 = ta_vadd79 * 2.0 + point(0.0, 0.0, 0.37);
    point ta_vscale81 = ta_vadd80 * 2.0;
    point ta_vscale82 = ta_vadd80 * 4.0;
    float ta_add83 = abs(ta_snoise5(ta_vadd80[0], ta_vadd80[1], ta_vadd80[2], 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale81[0], ta_vscale81[1], ta_vscale81[2], 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale82[0], ta_vscale82[1], ta_vscale82[2], 2.0));
    point ta_vscale84 = ta_vadd80 * 8.0;
    float ta_add85 = 0.5 + 0.5 * sin(min(max(6.0 * (ta_vadd79[0] * 1.0 + ta_vadd79[1] * 0.0 + ta_vadd79[2] * 0.0 + 0.8 * (ta_add83 + 0.125 * abs(ta_snoise5(ta_vscale84[0], ta_vscale84[1], ta_vscale84[2], 3.0)))), (-1e+15)), 1e+15));
    float ta_mul86 = 4.0 * min(max(ta_add85, 0.0), 1.0);
    float ta_min87 = min(floor(ta_mul86), 3.0);
    point ta_vsellt88 = ta_min87 < 2.0 ? point(0.0, 0.05, 0.15) : (ta_min87 < 3.0 ? point(0.0, 0.2, 0.4) : point(0.1, 0.45, 0.6));
    point ta_vscale89 = ta_vsellt88 * (-0.5);
    point ta_vsellt90 = ta_min87 < 2.0 ? (ta_min87 < 1.0 ? point(0.0, 0.05, 0.15) : point(0.0, 0.2, 0.4)) : (ta_min87 < 3.0 ? point(0.1, 0.45, 0.6) : point(0.6, 0.85, 0.9));
    point ta_vsellt91 = ta_min87 < 2.0 ? (ta_min87 < 1.0 ? point(0.0, 0.2, 0.4) : point(0.1, 0.45, 0.6)) : (ta_min87 < 3.0 ? point(0.6, 0.85, 0.9) : point(0.95, 1.0, 1.0));
    point ta_vsellt92 = ta_min87 < 2.0 ? (ta_min87 < 1.0 ? point(0.1, 0.45, 0.6) : point(0.6, 0.85, 0.9)) : point(0.95, 1.0, 1.0);
    float ta_sub93 = ta_mul86 - ta_min87;
    point ta_vscale94 = ((ta_vscale89 + ta_vsellt90 * 1.5 + ta_vsellt91 * (-1.5) + ta_vsellt92 * 0.5) * ta_sub93 + (ta_vsellt88 + ta_vsellt90 * (-2.5) + ta_vsellt91 * 2.0 + ta_vsellt92 * (-0.5))) * ta_sub93;
    point ta_rgb56 = (ta_vscale94 + (ta_vscale89 + ta_vsellt91 * 0.5)) * ta_sub93 + ta_vsellt90;
    color ta_c57 = color(ta_rgb56[0], ta_rgb56[1], ta_rgb56[2]);
    return ta_c57;
}

