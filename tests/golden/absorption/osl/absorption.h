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
    point ta_vadd58 = ta_P * 3.0 + point(0.2, 0.4, 0.37);
    point ta_vscale59 = ta_vadd58 * 2.0;
    point ta_vscale60 = ta_vadd58 * 4.0;
    float ta_add61 = ta_snoise5(ta_vadd58[0], ta_vadd58[1], ta_vadd58[2], 0.0) + 0.5 * ta_snoise5(ta_vscale59[0], ta_vscale59[1], ta_vscale59[2], 1.0) + 0.25 * ta_snoise5(ta_vscale60[0], ta_vscale60[1], ta_vscale60[2], 2.0);
    point ta_vscale62 = ta_vadd58 * 8.0;
    point ta_vscale63 = ta_vadd58 * 16.0;
    point ta_vscale64 = ta_vadd58 * 32.0;
    float ta_add65 = ta_add61 + 0.125 * ta_snoise5(ta_vscale62[0], ta_vscale62[1], ta_vscale62[2], 3.0) + 0.0625 * ta_snoise5(ta_vscale63[0], ta_vscale63[1], ta_vscale63[2], 4.0) + 0.03125 * ta_snoise5(ta_vscale64[0], ta_vscale64[1], ta_vscale64[2], 5.0);
    float ta_v55 = 0.5 + 0.7 * ta_add65;
    return ta_v55;
}

color ta_color(
    point ta_P,
    float ntime)
{
    point ta_vadd67 = ta_P * 3.0 + point(0.2, 0.4, 0.37);
    point ta_vscale68 = ta_vadd67 * 2.0;
    point ta_vscale69 = ta_vadd67 * 4.0;
    float ta_add70 = ta_snoise5(ta_vadd67[0], ta_vadd67[1], ta_vadd67[2], 0.0) + 0.5 * ta_snoise5(ta_vscale68[0], ta_vscale68[1], ta_vscale68[2], 1.0) + 0.25 * ta_snoise5(ta_vscale69[0], ta_vscale69[1], ta_vscale69[2], 2.0);
    point ta_vscale71 = ta_vadd67 * 8.0;
    point ta_vscale72 = ta_vadd67 * 16.0;
    point ta_vscale73 = ta_vadd67 * 32.0;
    float ta_add74 = ta_add70 + 0.125 * ta_snoise5(ta_vscale71[0], ta_vscale71[1], ta_vscale71[2], 3.0) + 0.0625 * ta_snoise5(ta_vscale72[0], ta_vscale72[1], ta_vscale72[2], 4.0) + 0.03125 * ta_snoise5(ta_vscale73[0], ta_vscale73[1], ta_vscale73[2], 5.0);
    float ta_mul75 = 9.0 * min(max(0.5 + 0.7 * ta_add74, 0.0), 1.0);
    float ta_min76 = min(floor(ta_mul75), 8.0);
    float ta_clamp77 = min(max(ntime, 0.0), 1.0);
    float ta_pow78 = pow(ta_clamp77, 4.0);
    point ta_vmix79 = point(0.1, 0.0, 0.3) * (1 - ta_pow78) + point(0.02, 0.02, 0.05) * ta_pow78;
    float ta_pow80 = pow(ta_clamp77, 3.5);
    point ta_vmix81 = point(0.2, 0.1, 0.6) * (1 - ta_pow80) + point(0.03, 0.03, 0.06) * ta_pow80;
    float ta_pow82 = pow(ta_clamp77, 3.0);
    point ta_vmix83 = point(0.1, 0.3, 0.8) * (1 - ta_pow82) + point(0.04, 0.04, 0.07) * ta_pow82;
    float ta_pow84 = pow(ta_clamp77, 2.5);
    point ta_vmix85 = point(0.0, 0.6, 0.7) * (1 - ta_pow84) + point(0.05, 0.05, 0.08) * ta_pow84;
    float ta_pow86 = pow(ta_clamp77, 2.0);
    point ta_vmix87 = point(0.1, 0.7, 0.3) * (1 - ta_pow86) + point(0.06, 0.06, 0.09) * ta_pow86;
    float ta_pow88 = pow(ta_clamp77, 1.6);
    point ta_vmix89 = point(0.6, 0.8, 0.1) * (1 - ta_pow88) + point(0.07, 0.07, 0.1) * ta_pow88;
    float ta_pow90 = pow(ta_clamp77, 1.3);
    point ta_vmix91 = point(0.9, 0.8, 0.1) * (1 - ta_pow90) + point(0.08, 0.08, 0.11) * ta_pow90;
    point ta_vmix92 = point(1.0, 0.5, 0.0) * (1 - ta_clamp77) + point(0.09, 0.09, 0.12) * ta_clamp77;
    point ta_vsellt93 = ta_min76 < 4.0 ? (ta_min76 < 2.0 ? ta_vmix79 : (ta_min76 < 3.0 ? ta_vmix81 : ta_vmix83)) : (ta_min76 < 6.0 ? (ta_min76 < 5.0 ? ta_vmix85 : ta_vmix87) : (ta_min76 < 7.0 ? ta_vmix89 : (ta_min76 < 8.0 ? ta_vmix91 : ta_vmix92)));
    point ta_vscale94 = ta_vsellt93 * (-0.5);
    float ta_pow95 = pow(ta_clamp77, 0.7);
    point ta_vmix96 = point(0.9, 0.2, 0.1) * (1 - ta_pow95) + point(0.1, 0.1, 0.13) * ta_pow95;
    point ta_vsellt97 = ta_min76 < 4.0 ? (ta_min76 < 2.0 ? (ta_min76 < 1.0 ? ta_vmix79 : ta_vmix81) : (ta_min76 < 3.0 ? ta_vmix83 : ta_vmix85)) : (ta_min76 < 6.0 ? (ta_min76 < 5.0 ? ta_vmix87 : ta_vmix89) : (ta_min76 < 7.0 ? ta_vmix91 : (ta_min76 < 8.0 ? ta_vmix92 : ta_vmix96)));
    float ta_pow98 = pow(ta_clamp77, 0.5);
    point ta_vmix99 = point(0.7, 0.0, 0.2) * (1 - ta_pow98) + point(0.11, 0.11, 0.14) * ta_pow98;
    point ta_vsellt100 = ta_min76 < 4.0 ? (ta_min76 < 2.0 ? (ta_min76 < 1.0 ? ta_vmix81 : ta_vmix83) : (ta_min76 < 3.0 ? ta_vmix85 : ta_vmix87)) : (ta_min76 < 6.0 ? (ta_min76 < 5.0 ? ta_vmix89 : ta_vmix91) : (ta_min76 < 7.0 ? ta_vmix92 : (ta_min76 < 8.0 ? ta_vmix96 : ta_vmix99)));
    point ta_vsellt101 = ta_min76 < 4.0 ? (ta_min76 < 2.0 ? (ta_min76 < 1.0 ? ta_vmix83 : ta_vmix85) : (ta_min76 < 3.0 ? ta_vmix87 : ta_vmix89)) : (ta_min76 < 6.0 ? (ta_min76 < 5.0 ? ta_vmix91 : ta_vmix92) : (ta_min76 < 7.0 ? ta_vmix96 : ta_vmix99));
    float ta_sub102 = ta_mul75 - ta_min76;
    point ta_vscale103 = ((ta_vscale94 + ta_vsellt97 * 1.5 + ta_vsellt100 * (-1.5) + ta_vsellt101 * 0.5) * ta_sub102 + (ta_vsellt93 + ta_vsellt97 * (-2.5) + ta_vsellt100 * 2.0 + ta_vsellt101 * (-0.5))) * ta_sub102;
    point ta_rgb56 = (ta_vscale103 + (ta_vscale94 + ta_vsellt100 * 0.5)) * ta_sub102 + ta_vsellt97;
    color ta_c57 = color(ta_rgb56[0], ta_rgb56[1], ta_rgb56[2]);
    return ta_c57;
}

