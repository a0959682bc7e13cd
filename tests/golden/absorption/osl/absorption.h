/* texanim OSL include absorption_t (exact mode: the reference noise): generated, do not edit.
 * #include it in a shader, then call
 *   float absorption_t_value(point P, float ntime, ...)  the texture value
 *   color absorption_t_color(point P, float ntime, ...)  its linear colour
 * with ntime the normalised time in [0,1] and P in the texture's space
 * (e.g. transform("object", P)); the exposed parameters follow ntime. Every
 * name starts with absorption_t_. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
float absorption_t_perm0(float absorption_t_v6)
{
    float absorption_t_imod7 = absorption_t_v6 - 289.0 * floor((absorption_t_v6 + 0.5) / 289.0);
    float absorption_t_mul8 = (34.0 * absorption_t_imod7 + 10.0) * absorption_t_imod7;
    return absorption_t_mul8 - 289.0 * floor((absorption_t_mul8 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
float absorption_t_fade1(float absorption_t_t10)
{
    return absorption_t_t10 * absorption_t_t10 * absorption_t_t10 * (absorption_t_t10 * (absorption_t_t10 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
float absorption_t_lerp2(float absorption_t_t12, float absorption_t_a13, float absorption_t_b14)
{
    return absorption_t_a13 + absorption_t_t12 * (absorption_t_b14 - absorption_t_a13);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
float absorption_t_cell3(float absorption_t_v16, float absorption_t_sm17)
{
    float absorption_t_add18 = floor(absorption_t_v16) + absorption_t_sm17;
    float absorption_t_sub19 = absorption_t_add18 - 289.0 * floor(absorption_t_add18 * 0.0034602076124567475);
    float absorption_t_sellt20 = absorption_t_sub19 < 0.0 ? absorption_t_sub19 + 289.0 : absorption_t_sub19;
    return absorption_t_sellt20 < 288.5 ? absorption_t_sellt20 : absorption_t_sellt20 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
float absorption_t_grad4(float absorption_t_h22, float absorption_t_x23, float absorption_t_y24, float absorption_t_z25)
{
    float absorption_t_imod26 = absorption_t_h22 - 16.0 * floor((absorption_t_h22 + 0.5) / 16.0);
    float absorption_t_imod27 = absorption_t_imod26 - 2.0 * floor((absorption_t_imod26 + 0.5) / 2.0);
    float absorption_t_sellt28 = absorption_t_imod26 < 7.5 ? absorption_t_x23 : absorption_t_y24;
    float absorption_t_floor29 = floor(absorption_t_imod26 * 0.5);
    float absorption_t_sellt30 = absorption_t_imod26 < 3.5 ? absorption_t_y24 : (absorption_t_imod26 < 11.5 ? absorption_t_z25 : (absorption_t_imod27 < 0.5 ? absorption_t_x23 : absorption_t_z25));
    return (absorption_t_imod27 < 0.5 ? absorption_t_sellt28 : -absorption_t_sellt28) + (absorption_t_floor29 - 2.0 * floor((absorption_t_floor29 + 0.5) / 2.0) < 0.5 ? absorption_t_sellt30 : -absorption_t_sellt30);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
float absorption_t_snoise5(float absorption_t_x32, float absorption_t_y33, float absorption_t_z34, float absorption_t_sm35)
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
    float absorption_t_add46 = absorption_t_perm0(absorption_t_cell41 + 1.0) + absorption_t_cell42;
    float absorption_t_add47 = absorption_t_perm0(absorption_t_add46) + absorption_t_cell44;
    float absorption_t_sub48 = absorption_t_sub39 - 1.0;
    float absorption_t_add49 = absorption_t_perm0(absorption_t_add43 + 1.0) + absorption_t_cell44;
    float absorption_t_sub50 = absorption_t_sub37 - 1.0;
    float absorption_t_add51 = absorption_t_perm0(absorption_t_add46 + 1.0) + absorption_t_cell44;
    float absorption_t_sub52 = absorption_t_sub36 - 1.0;
    float absorption_t_lerp53 = absorption_t_lerp2(absorption_t_fade38, absorption_t_lerp2(absorption_t_fade40, absorption_t_grad4(absorption_t_perm0(absorption_t_add45 + 1.0), absorption_t_sub39, absorption_t_sub37, absorption_t_sub52), absorption_t_grad4(absorption_t_perm0(absorption_t_add47 + 1.0), absorption_t_sub48, absorption_t_sub37, absorption_t_sub52)), absorption_t_lerp2(absorption_t_fade40, absorption_t_grad4(absorption_t_perm0(absorption_t_add49 + 1.0), absorption_t_sub39, absorption_t_sub50, absorption_t_sub52), absorption_t_grad4(absorption_t_perm0(absorption_t_add51 + 1.0), absorption_t_sub48, absorption_t_sub50, absorption_t_sub52)));
    return 0.96 * absorption_t_lerp2(absorption_t_fade1(absorption_t_sub36), absorption_t_lerp2(absorption_t_fade38, absorption_t_lerp2(absorption_t_fade40, absorption_t_grad4(absorption_t_perm0(absorption_t_add45), absorption_t_sub39, absorption_t_sub37, absorption_t_sub36), absorption_t_grad4(absorption_t_perm0(absorption_t_add47), absorption_t_sub48, absorption_t_sub37, absorption_t_sub36)), absorption_t_lerp2(absorption_t_fade40, absorption_t_grad4(absorption_t_perm0(absorption_t_add49), absorption_t_sub39, absorption_t_sub50, absorption_t_sub36), absorption_t_grad4(absorption_t_perm0(absorption_t_add51), absorption_t_sub48, absorption_t_sub50, absorption_t_sub36))), absorption_t_lerp53);
}

float absorption_t_value(
    point absorption_t_P,
    float ntime)
{
    point absorption_t_vadd58 = absorption_t_P * 3.0 + point(0.2, 0.4, 0.37);
    point absorption_t_vscale59 = absorption_t_vadd58 * 2.0;
    point absorption_t_vscale60 = absorption_t_vadd58 * 4.0;
    float absorption_t_add61 = absorption_t_snoise5(absorption_t_vadd58[0], absorption_t_vadd58[1], absorption_t_vadd58[2], 0.0) + 0.5 * absorption_t_snoise5(absorption_t_vscale59[0], absorption_t_vscale59[1], absorption_t_vscale59[2], 1.0) + 0.25 * absorption_t_snoise5(absorption_t_vscale60[0], absorption_t_vscale60[1], absorption_t_vscale60[2], 2.0);
    point absorption_t_vscale62 = absorption_t_vadd58 * 8.0;
    point absorption_t_vscale63 = absorption_t_vadd58 * 16.0;
    point absorption_t_vscale64 = absorption_t_vadd58 * 32.0;
    float absorption_t_add65 = absorption_t_add61 + 0.125 * absorption_t_snoise5(absorption_t_vscale62[0], absorption_t_vscale62[1], absorption_t_vscale62[2], 3.0) + 0.0625 * absorption_t_snoise5(absorption_t_vscale63[0], absorption_t_vscale63[1], absorption_t_vscale63[2], 4.0) + 0.03125 * absorption_t_snoise5(absorption_t_vscale64[0], absorption_t_vscale64[1], absorption_t_vscale64[2], 5.0);
    float absorption_t_v55 = 0.5 + 0.7 * absorption_t_add65;
    return absorption_t_v55;
}

color absorption_t_color(
    point absorption_t_P,
    float ntime)
{
    point absorption_t_vadd67 = absorption_t_P * 3.0 + point(0.2, 0.4, 0.37);
    point absorption_t_vscale68 = absorption_t_vadd67 * 2.0;
    point absorption_t_vscale69 = absorption_t_vadd67 * 4.0;
    float absorption_t_add70 = absorption_t_snoise5(absorption_t_vadd67[0], absorption_t_vadd67[1], absorption_t_vadd67[2], 0.0) + 0.5 * absorption_t_snoise5(absorption_t_vscale68[0], absorption_t_vscale68[1], absorption_t_vscale68[2], 1.0) + 0.25 * absorption_t_snoise5(absorption_t_vscale69[0], absorption_t_vscale69[1], absorption_t_vscale69[2], 2.0);
    point absorption_t_vscale71 = absorption_t_vadd67 * 8.0;
    point absorption_t_vscale72 = absorption_t_vadd67 * 16.0;
    point absorption_t_vscale73 = absorption_t_vadd67 * 32.0;
    float absorption_t_add74 = absorption_t_add70 + 0.125 * absorption_t_snoise5(absorption_t_vscale71[0], absorption_t_vscale71[1], absorption_t_vscale71[2], 3.0) + 0.0625 * absorption_t_snoise5(absorption_t_vscale72[0], absorption_t_vscale72[1], absorption_t_vscale72[2], 4.0) + 0.03125 * absorption_t_snoise5(absorption_t_vscale73[0], absorption_t_vscale73[1], absorption_t_vscale73[2], 5.0);
    float absorption_t_mul75 = 9.0 * min(max(0.5 + 0.7 * absorption_t_add74, 0.0), 1.0);
    float absorption_t_min76 = min(floor(absorption_t_mul75), 8.0);
    float absorption_t_clamp77 = min(max(ntime, 0.0), 1.0);
    float absorption_t_pow78 = pow(absorption_t_clamp77, 4.0);
    point absorption_t_vmix79 = point(0.1, 0.0, 0.3) * (1 - absorption_t_pow78) + point(0.02, 0.02, 0.05) * absorption_t_pow78;
    float absorption_t_pow80 = pow(absorption_t_clamp77, 3.5);
    point absorption_t_vmix81 = point(0.2, 0.1, 0.6) * (1 - absorption_t_pow80) + point(0.03, 0.03, 0.06) * absorption_t_pow80;
    float absorption_t_pow82 = pow(absorption_t_clamp77, 3.0);
    point absorption_t_vmix83 = point(0.1, 0.3, 0.8) * (1 - absorption_t_pow82) + point(0.04, 0.04, 0.07) * absorption_t_pow82;
    float absorption_t_pow84 = pow(absorption_t_clamp77, 2.5);
    point absorption_t_vmix85 = point(0.0, 0.6, 0.7) * (1 - absorption_t_pow84) + point(0.05, 0.05, 0.08) * absorption_t_pow84;
    float absorption_t_pow86 = pow(absorption_t_clamp77, 2.0);
    point absorption_t_vmix87 = point(0.1, 0.7, 0.3) * (1 - absorption_t_pow86) + point(0.06, 0.06, 0.09) * absorption_t_pow86;
    float absorption_t_pow88 = pow(absorption_t_clamp77, 1.6);
    point absorption_t_vmix89 = point(0.6, 0.8, 0.1) * (1 - absorption_t_pow88) + point(0.07, 0.07, 0.1) * absorption_t_pow88;
    float absorption_t_pow90 = pow(absorption_t_clamp77, 1.3);
    point absorption_t_vmix91 = point(0.9, 0.8, 0.1) * (1 - absorption_t_pow90) + point(0.08, 0.08, 0.11) * absorption_t_pow90;
    point absorption_t_vmix92 = point(1.0, 0.5, 0.0) * (1 - absorption_t_clamp77) + point(0.09, 0.09, 0.12) * absorption_t_clamp77;
    point absorption_t_vsellt93 = absorption_t_min76 < 4.0 ? (absorption_t_min76 < 2.0 ? absorption_t_vmix79 : (absorption_t_min76 < 3.0 ? absorption_t_vmix81 : absorption_t_vmix83)) : (absorption_t_min76 < 6.0 ? (absorption_t_min76 < 5.0 ? absorption_t_vmix85 : absorption_t_vmix87) : (absorption_t_min76 < 7.0 ? absorption_t_vmix89 : (absorption_t_min76 < 8.0 ? absorption_t_vmix91 : absorption_t_vmix92)));
    point absorption_t_vscale94 = absorption_t_vsellt93 * (-0.5);
    float absorption_t_pow95 = pow(absorption_t_clamp77, 0.7);
    point absorption_t_vmix96 = point(0.9, 0.2, 0.1) * (1 - absorption_t_pow95) + point(0.1, 0.1, 0.13) * absorption_t_pow95;
    point absorption_t_vsellt97 = absorption_t_min76 < 4.0 ? (absorption_t_min76 < 2.0 ? (absorption_t_min76 < 1.0 ? absorption_t_vmix79 : absorption_t_vmix81) : (absorption_t_min76 < 3.0 ? absorption_t_vmix83 : absorption_t_vmix85)) : (absorption_t_min76 < 6.0 ? (absorption_t_min76 < 5.0 ? absorption_t_vmix87 : absorption_t_vmix89) : (absorption_t_min76 < 7.0 ? absorption_t_vmix91 : (absorption_t_min76 < 8.0 ? absorption_t_vmix92 : absorption_t_vmix96)));
    float absorption_t_pow98 = pow(absorption_t_clamp77, 0.5);
    point absorption_t_vmix99 = point(0.7, 0.0, 0.2) * (1 - absorption_t_pow98) + point(0.11, 0.11, 0.14) * absorption_t_pow98;
    point absorption_t_vsellt100 = absorption_t_min76 < 4.0 ? (absorption_t_min76 < 2.0 ? (absorption_t_min76 < 1.0 ? absorption_t_vmix81 : absorption_t_vmix83) : (absorption_t_min76 < 3.0 ? absorption_t_vmix85 : absorption_t_vmix87)) : (absorption_t_min76 < 6.0 ? (absorption_t_min76 < 5.0 ? absorption_t_vmix89 : absorption_t_vmix91) : (absorption_t_min76 < 7.0 ? absorption_t_vmix92 : (absorption_t_min76 < 8.0 ? absorption_t_vmix96 : absorption_t_vmix99)));
    point absorption_t_vsellt101 = absorption_t_min76 < 4.0 ? (absorption_t_min76 < 2.0 ? (absorption_t_min76 < 1.0 ? absorption_t_vmix83 : absorption_t_vmix85) : (absorption_t_min76 < 3.0 ? absorption_t_vmix87 : absorption_t_vmix89)) : (absorption_t_min76 < 6.0 ? (absorption_t_min76 < 5.0 ? absorption_t_vmix91 : absorption_t_vmix92) : (absorption_t_min76 < 7.0 ? absorption_t_vmix96 : absorption_t_vmix99));
    float absorption_t_sub102 = absorption_t_mul75 - absorption_t_min76;
    point absorption_t_vscale103 = ((absorption_t_vscale94 + absorption_t_vsellt97 * 1.5 + absorption_t_vsellt100 * (-1.5) + absorption_t_vsellt101 * 0.5) * absorption_t_sub102 + (absorption_t_vsellt93 + absorption_t_vsellt97 * (-2.5) + absorption_t_vsellt100 * 2.0 + absorption_t_vsellt101 * (-0.5))) * absorption_t_sub102;
    point absorption_t_rgb56 = (absorption_t_vscale103 + (absorption_t_vscale94 + absorption_t_vsellt100 * 0.5)) * absorption_t_sub102 + absorption_t_vsellt97;
    color absorption_t_c57 = color(absorption_t_rgb56[0], absorption_t_rgb56[1], absorption_t_rgb56[2]);
    return absorption_t_c57;
}

