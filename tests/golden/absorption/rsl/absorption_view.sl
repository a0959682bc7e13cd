/* texanim view shader (exact mode: the reference noise): generated, do not edit.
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

surface absorption_t_view(
    float ntime = 0)
{
    /* The reference camera: orthographic, down -z onto the plane z = 0;
     * P lies on the view window there: the texture point is P. */
    point absorption_t_w55 = transform("shader", P);
    point absorption_t_P = point(xcomp(absorption_t_w55), ycomp(absorption_t_w55), 0);
    point absorption_t_vadd56 = absorption_t_P * 3 + point(0.2, 0.4, 0.37);
    point absorption_t_vscale57 = absorption_t_vadd56 * 2;
    point absorption_t_vscale58 = absorption_t_vadd56 * 4;
    float absorption_t_add59 = absorption_t_snoise5(xcomp(absorption_t_vadd56), ycomp(absorption_t_vadd56), zcomp(absorption_t_vadd56), 0) + 0.5 * absorption_t_snoise5(xcomp(absorption_t_vscale57), ycomp(absorption_t_vscale57), zcomp(absorption_t_vscale57), 1) + 0.25 * absorption_t_snoise5(xcomp(absorption_t_vscale58), ycomp(absorption_t_vscale58), zcomp(absorption_t_vscale58), 2);
    point absorption_t_vscale60 = absorption_t_vadd56 * 8;
    point absorption_t_vscale61 = absorption_t_vadd56 * 16;
    point absorption_t_vscale62 = absorption_t_vadd56 * 32;
    float absorption_t_add63 = absorption_t_add59 + 0.125 * absorption_t_snoise5(xcomp(absorption_t_vscale60), ycomp(absorption_t_vscale60), zcomp(absorption_t_vscale60), 3) + 0.0625 * absorption_t_snoise5(xcomp(absorption_t_vscale61), ycomp(absorption_t_vscale61), zcomp(absorption_t_vscale61), 4) + 0.03125 * absorption_t_snoise5(xcomp(absorption_t_vscale62), ycomp(absorption_t_vscale62), zcomp(absorption_t_vscale62), 5);
    float absorption_t_mul64 = 9 * min(max(0.5 + 0.7 * absorption_t_add63, 0), 1);
    float absorption_t_min65 = min(floor(absorption_t_mul64), 8);
    uniform float absorption_t_clamp66 = min(max(ntime, 0), 1);
    uniform float absorption_t_pow67 = pow(absorption_t_clamp66, 4);
    uniform point absorption_t_vmix68 = point(0.1, 0, 0.3) * (1 - absorption_t_pow67) + point(0.02, 0.02, 0.05) * absorption_t_pow67;
    uniform float absorption_t_pow69 = pow(absorption_t_clamp66, 3.5);
    uniform point absorption_t_vmix70 = point(0.2, 0.1, 0.6) * (1 - absorption_t_pow69) + point(0.03, 0.03, 0.06) * absorption_t_pow69;
    uniform float absorption_t_pow71 = pow(absorption_t_clamp66, 3);
    uniform point absorption_t_vmix72 = point(0.1, 0.3, 0.8) * (1 - absorption_t_pow71) + point(0.04, 0.04, 0.07) * absorption_t_pow71;
    point absorption_t_vsellt73 = absorption_t_min65 < 3 ? absorption_t_vmix70 : absorption_t_vmix72;
    point absorption_t_vsellt74 = absorption_t_min65 < 2 ? absorption_t_vmix68 : absorption_t_vsellt73;
    uniform float absorption_t_pow75 = pow(absorption_t_clamp66, 2.5);
    uniform point absorption_t_vmix76 = point(0, 0.6, 0.7) * (1 - absorption_t_pow75) + point(0.05, 0.05, 0.08) * absorption_t_pow75;
    uniform float absorption_t_pow77 = pow(absorption_t_clamp66, 2);
    uniform point absorption_t_vmix78 = point(0.1, 0.7, 0.3) * (1 - absorption_t_pow77) + point(0.06, 0.06, 0.09) * absorption_t_pow77;
    point absorption_t_vsellt79 = absorption_t_min65 < 5 ? absorption_t_vmix76 : absorption_t_vmix78;
    uniform float absorption_t_pow80 = pow(absorption_t_clamp66, 1.6);
    uniform point absorption_t_vmix81 = point(0.6, 0.8, 0.1) * (1 - absorption_t_pow80) + point(0.07, 0.07, 0.1) * absorption_t_pow80;
    uniform float absorption_t_pow82 = pow(absorption_t_clamp66, 1.3);
    uniform point absorption_t_vmix83 = point(0.9, 0.8, 0.1) * (1 - absorption_t_pow82) + point(0.08, 0.08, 0.11) * absorption_t_pow82;
    uniform point absorption_t_vmix84 = point(1, 0.5, 0) * (1 - absorption_t_clamp66) + point(0.09, 0.09, 0.12) * absorption_t_clamp66;
    point absorption_t_vsellt85 = absorption_t_min65 < 8 ? absorption_t_vmix83 : absorption_t_vmix84;
    point absorption_t_vsellt86 = absorption_t_min65 < 7 ? absorption_t_vmix81 : absorption_t_vsellt85;
    point absorption_t_vsellt87 = absorption_t_min65 < 6 ? absorption_t_vsellt79 : absorption_t_vsellt86;
    point absorption_t_vsellt88 = absorption_t_min65 < 4 ? absorption_t_vsellt74 : absorption_t_vsellt87;
    point absorption_t_vscale89 = absorption_t_vsellt88 * (-0.5);
    point absorption_t_vsellt90 = absorption_t_min65 < 1 ? absorption_t_vmix68 : absorption_t_vmix70;
    point absorption_t_vsellt91 = absorption_t_min65 < 3 ? absorption_t_vmix72 : absorption_t_vmix76;
    point absorption_t_vsellt92 = absorption_t_min65 < 2 ? absorption_t_vsellt90 : absorption_t_vsellt91;
    point absorption_t_vsellt93 = absorption_t_min65 < 5 ? absorption_t_vmix78 : absorption_t_vmix81;
    uniform float absorption_t_pow94 = pow(absorption_t_clamp66, 0.7);
    uniform point absorption_t_vmix95 = point(0.9, 0.2, 0.1) * (1 - absorption_t_pow94) + point(0.1, 0.1, 0.13) * absorption_t_pow94;
    point absorption_t_vsellt96 = absorption_t_min65 < 8 ? absorption_t_vmix84 : absorption_t_vmix95;
    point absorption_t_vsellt97 = absorption_t_min65 < 7 ? absorption_t_vmix83 : absorption_t_vsellt96;
    point absorption_t_vsellt98 = absorption_t_min65 < 6 ? absorption_t_vsellt93 : absorption_t_vsellt97;
    point absorption_t_vsellt99 = absorption_t_min65 < 4 ? absorption_t_vsellt92 : absorption_t_vsellt98;
    point absorption_t_vsellt100 = absorption_t_min65 < 1 ? absorption_t_vmix70 : absorption_t_vmix72;
    point absorption_t_vsellt101 = absorption_t_min65 < 3 ? absorption_t_vmix76 : absorption_t_vmix78;
    point absorption_t_vsellt102 = absorption_t_min65 < 2 ? absorption_t_vsellt100 : absorption_t_vsellt101;
    point absorption_t_vsellt103 = absorption_t_min65 < 5 ? absorption_t_vmix81 : absorption_t_vmix83;
    uniform float absorption_t_pow104 = pow(absorption_t_clamp66, 0.5);
    uniform point absorption_t_vmix105 = point(0.7, 0, 0.2) * (1 - absorption_t_pow104) + point(0.11, 0.11, 0.14) * absorption_t_pow104;
    point absorption_t_vsellt106 = absorption_t_min65 < 8 ? absorption_t_vmix95 : absorption_t_vmix105;
    point absorption_t_vsellt107 = absorption_t_min65 < 7 ? absorption_t_vmix84 : absorption_t_vsellt106;
    point absorption_t_vsellt108 = absorption_t_min65 < 6 ? absorption_t_vsellt103 : absorption_t_vsellt107;
    point absorption_t_vsellt109 = absorption_t_min65 < 4 ? absorption_t_vsellt102 : absorption_t_vsellt108;
    point absorption_t_vsellt110 = absorption_t_min65 < 1 ? absorption_t_vmix72 : absorption_t_vmix76;
    point absorption_t_vsellt111 = absorption_t_min65 < 3 ? absorption_t_vmix78 : absorption_t_vmix81;
    point absorption_t_vsellt112 = absorption_t_min65 < 2 ? absorption_t_vsellt110 : absorption_t_vsellt111;
    point absorption_t_vsellt113 = absorption_t_min65 < 5 ? absorption_t_vmix83 : absorption_t_vmix84;
    point absorption_t_vsellt114 = absorption_t_min65 < 7 ? absorption_t_vmix95 : absorption_t_vmix105;
    point absorption_t_vsellt115 = absorption_t_min65 < 6 ? absorption_t_vsellt113 : absorption_t_vsellt114;
    point absorption_t_vsellt116 = absorption_t_min65 < 4 ? absorption_t_vsellt112 : absorption_t_vsellt115;
    float absorption_t_sub117 = absorption_t_mul64 - absorption_t_min65;
    point absorption_t_vscale118 = ((absorption_t_vscale89 + absorption_t_vsellt99 * 1.5 + absorption_t_vsellt109 * (-1.5) + absorption_t_vsellt116 * 0.5) * absorption_t_sub117 + (absorption_t_vsellt88 + absorption_t_vsellt99 * (-2.5) + absorption_t_vsellt109 * 2 + absorption_t_vsellt116 * (-0.5))) * absorption_t_sub117;
    point absorption_t_rgb = (absorption_t_vscale118 + (absorption_t_vscale89 + absorption_t_vsellt109 * 0.5)) * absorption_t_sub117 + absorption_t_vsellt99;
    color absorption_t_color = color(xcomp(absorption_t_rgb), ycomp(absorption_t_rgb), zcomp(absorption_t_rgb));
    Oi = Os;
    Ci = Os * absorption_t_color;
}
