/* texanim view shader (exact mode: the reference noise): generated, do not edit.
 * ntime is the normalised time in [0,1]; IR vectors are points. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
float ta_perm0(float ta_v6)
{
    float ta_imod7 = ta_v6 - 289 * floor((ta_v6 + 0.5) / 289);
    float ta_mul8 = (34 * ta_imod7 + 10) * ta_imod7;
    return ta_mul8 - 289 * floor((ta_mul8 + 0.5) / 289);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
float ta_fade1(float ta_t10)
{
    return ta_t10 * ta_t10 * ta_t10 * (ta_t10 * (ta_t10 * 6 - 15) + 10);
}

/* a + t (b - a) */
float ta_lerp2(float ta_t12; float ta_a13; float ta_b14)
{
    return ta_a13 + ta_t12 * (ta_b14 - ta_a13);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
float ta_cell3(float ta_v16; float ta_sm17)
{
    float ta_add18 = floor(ta_v16) + ta_sm17;
    float ta_sub19 = ta_add18 - 289 * floor(ta_add18 * 0.0034602076124567475);
    float ta_sellt20 = ta_sub19 < 0 ? ta_sub19 + 289 : ta_sub19;
    return ta_sellt20 < 288.5 ? ta_sellt20 : ta_sellt20 - 289;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
float ta_grad4(float ta_h22; float ta_x23; float ta_y24; float ta_z25)
{
    float ta_imod26 = ta_h22 - 16 * floor((ta_h22 + 0.5) / 16);
    float ta_imod27 = ta_imod26 - 2 * floor((ta_imod26 + 0.5) / 2);
    float ta_sellt28 = ta_imod26 < 7.5 ? ta_x23 : ta_y24;
    float ta_floor29 = floor(ta_imod26 * 0.5);
    float ta_sellt30 = ta_imod26 < 3.5 ? ta_y24 : (ta_imod26 < 11.5 ? ta_z25 : (ta_imod27 < 0.5 ? ta_x23 : ta_z25));
    return (ta_imod27 < 0.5 ? ta_sellt28 : -ta_sellt28) + (ta_floor29 - 2 * floor((ta_floor29 + 0.5) / 2) < 0.5 ? ta_sellt30 : -ta_sellt30);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
float ta_snoise5(float ta_x32; float ta_y33; float ta_z34; float ta_sm35)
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
    float ta_add46 = ta_perm0(ta_cell41 + 1) + ta_cell42;
    float ta_add47 = ta_perm0(ta_add46) + ta_cell44;
    float ta_sub48 = ta_sub39 - 1;
    float ta_add49 = ta_perm0(ta_add43 + 1) + ta_cell44;
    float ta_sub50 = ta_sub37 - 1;
    float ta_add51 = ta_perm0(ta_add46 + 1) + ta_cell44;
    float ta_sub52 = ta_sub36 - 1;
    float ta_lerp53 = ta_lerp2(ta_fade38, ta_lerp2(ta_fade40, ta_grad4(ta_perm0(ta_add45 + 1), ta_sub39, ta_sub37, ta_sub52), ta_grad4(ta_perm0(ta_add47 + 1), ta_sub48, ta_sub37, ta_sub52)), ta_lerp2(ta_fade40, ta_grad4(ta_perm0(ta_add49 + 1), ta_sub39, ta_sub50, ta_sub52), ta_grad4(ta_perm0(ta_add51 + 1), ta_sub48, ta_sub50, ta_sub52)));
    return 0.96 * ta_lerp2(ta_fade1(ta_sub36), ta_lerp2(ta_fade38, ta_lerp2(ta_fade40, ta_grad4(ta_perm0(ta_add45), ta_sub39, ta_sub37, ta_sub36), ta_grad4(ta_perm0(ta_add47), ta_sub48, ta_sub37, ta_sub36)), ta_lerp2(ta_fade40, ta_grad4(ta_perm0(ta_add49), ta_sub39, ta_sub50, ta_sub36), ta_grad4(ta_perm0(ta_add51), ta_sub48, ta_sub50, ta_sub36))), ta_lerp53);
}

surface ta_view(
    float ntime = 0)
{
    /* The reference camera: orthographic, down -z onto the plane z = 0;
     * P lies on the view window there: the texture point is P. */
    point ta_w55 = transform("shader", P);
    point ta_P = point(xcomp(ta_w55), ycomp(ta_w55), 0);
    point ta_vadd56 = ta_P * 3 + point(0.2, 0.4, 0.37);
    point ta_vscale57 = ta_vadd56 * 2;
    point ta_vscale58 = ta_vadd56 * 4;
    float ta_add59 = ta_snoise5(xcomp(ta_vadd56), ycomp(ta_vadd56), zcomp(ta_vadd56), 0) + 0.5 * ta_snoise5(xcomp(ta_vscale57), ycomp(ta_vscale57), zcomp(ta_vscale57), 1) + 0.25 * ta_snoise5(xcomp(ta_vscale58), ycomp(ta_vscale58), zcomp(ta_vscale58), 2);
    point ta_vscale60 = ta_vadd56 * 8;
    point ta_vscale61 = ta_vadd56 * 16;
    point ta_vscale62 = ta_vadd56 * 32;
    float ta_add63 = ta_add59 + 0.125 * ta_snoise5(xcomp(ta_vscale60), ycomp(ta_vscale60), zcomp(ta_vscale60), 3) + 0.0625 * ta_snoise5(xcomp(ta_vscale61), ycomp(ta_vscale61), zcomp(ta_vscale61), 4) + 0.03125 * ta_snoise5(xcomp(ta_vscale62), ycomp(ta_vscale62), zcomp(ta_vscale62), 5);
    float ta_mul64 = 9 * min(max(0.5 + 0.7 * ta_add63, 0), 1);
    float ta_min65 = min(floor(ta_mul64), 8);
    uniform float ta_clamp66 = min(max(ntime, 0), 1);
    uniform float ta_pow67 = pow(ta_clamp66, 4);
    uniform point ta_vmix68 = point(0.1, 0, 0.3) * (1 - ta_pow67) + point(0.02, 0.02, 0.05) * ta_pow67;
    uniform float ta_pow69 = pow(ta_clamp66, 3.5);
    uniform point ta_vmix70 = point(0.2, 0.1, 0.6) * (1 - ta_pow69) + point(0.03, 0.03, 0.06) * ta_pow69;
    uniform float ta_pow71 = pow(ta_clamp66, 3);
    uniform point ta_vmix72 = point(0.1, 0.3, 0.8) * (1 - ta_pow71) + point(0.04, 0.04, 0.07) * ta_pow71;
    point ta_vsellt73 = ta_min65 < 3 ? ta_vmix70 : ta_vmix72;
    point ta_vsellt74 = ta_min65 < 2 ? ta_vmix68 : ta_vsellt73;
    uniform float ta_pow75 = pow(ta_clamp66, 2.5);
    uniform point ta_vmix76 = point(0, 0.6, 0.7) * (1 - ta_pow75) + point(0.05, 0.05, 0.08) * ta_pow75;
    uniform float ta_pow77 = pow(ta_clamp66, 2);
    uniform point ta_vmix78 = point(0.1, 0.7, 0.3) * (1 - ta_pow77) + point(0.06, 0.06, 0.09) * ta_pow77;
    point ta_vsellt79 = ta_min65 < 5 ? ta_vmix76 : ta_vmix78;
    uniform float ta_pow80 = pow(ta_clamp66, 1.6);
    uniform point ta_vmix81 = point(0.6, 0.8, 0.1) * (1 - ta_pow80) + point(0.07, 0.07, 0.1) * ta_pow80;
    uniform float ta_pow82 = pow(ta_clamp66, 1.3);
    uniform point ta_vmix83 = point(0.9, 0.8, 0.1) * (1 - ta_pow82) + point(0.08, 0.08, 0.11) * ta_pow82;
    uniform point ta_vmix84 = point(1, 0.5, 0) * (1 - ta_clamp66) + point(0.09, 0.09, 0.12) * ta_clamp66;
    point ta_vsellt85 = ta_min65 < 8 ? ta_vmix83 : ta_vmix84;
    point ta_vsellt86 = ta_min65 < 7 ? ta_vmix81 : ta_vsellt85;
    point ta_vsellt87 = ta_min65 < 6 ? ta_vsellt79 : ta_vsellt86;
    point ta_vsellt88 = ta_min65 < 4 ? ta_vsellt74 : ta_vsellt87;
    point ta_vscale89 = ta_vsellt88 * (-0.5);
    point ta_vsellt90 = ta_min65 < 1 ? ta_vmix68 : ta_vmix70;
    point ta_vsellt91 = ta_min65 < 3 ? ta_vmix72 : ta_vmix76;
    point ta_vsellt92 = ta_min65 < 2 ? ta_vsellt90 : ta_vsellt91;
    point ta_vsellt93 = ta_min65 < 5 ? ta_vmix78 : ta_vmix81;
    uniform float ta_pow94 = pow(ta_clamp66, 0.7);
    uniform point ta_vmix95 = point(0.9, 0.2, 0.1) * (1 - ta_pow94) + point(0.1, 0.1, 0.13) * ta_pow94;
    point ta_vsellt96 = ta_min65 < 8 ? ta_vmix84 : ta_vmix95;
    point ta_vsellt97 = ta_min65 < 7 ? ta_vmix83 : ta_vsellt96;
    point ta_vsellt98 = ta_min65 < 6 ? ta_vsellt93 : ta_vsellt97;
    point ta_vsellt99 = ta_min65 < 4 ? ta_vsellt92 : ta_vsellt98;
    point ta_vsellt100 = ta_min65 < 1 ? ta_vmix70 : ta_vmix72;
    point ta_vsellt101 = ta_min65 < 3 ? ta_vmix76 : ta_vmix78;
    point ta_vsellt102 = ta_min65 < 2 ? ta_vsellt100 : ta_vsellt101;
    point ta_vsellt103 = ta_min65 < 5 ? ta_vmix81 : ta_vmix83;
    uniform float ta_pow104 = pow(ta_clamp66, 0.5);
    uniform point ta_vmix105 = point(0.7, 0, 0.2) * (1 - ta_pow104) + point(0.11, 0.11, 0.14) * ta_pow104;
    point ta_vsellt106 = ta_min65 < 8 ? ta_vmix95 : ta_vmix105;
    point ta_vsellt107 = ta_min65 < 7 ? ta_vmix84 : ta_vsellt106;
    point ta_vsellt108 = ta_min65 < 6 ? ta_vsellt103 : ta_vsellt107;
    point ta_vsellt109 = ta_min65 < 4 ? ta_vsellt102 : ta_vsellt108;
    point ta_vsellt110 = ta_min65 < 1 ? ta_vmix72 : ta_vmix76;
    point ta_vsellt111 = ta_min65 < 3 ? ta_vmix78 : ta_vmix81;
    point ta_vsellt112 = ta_min65 < 2 ? ta_vsellt110 : ta_vsellt111;
    point ta_vsellt113 = ta_min65 < 5 ? ta_vmix83 : ta_vmix84;
    point ta_vsellt114 = ta_min65 < 7 ? ta_vmix95 : ta_vmix105;
    point ta_vsellt115 = ta_min65 < 6 ? ta_vsellt113 : ta_vsellt114;
    point ta_vsellt116 = ta_min65 < 4 ? ta_vsellt112 : ta_vsellt115;
    float ta_sub117 = ta_mul64 - ta_min65;
    point ta_vscale118 = ((ta_vscale89 + ta_vsellt99 * 1.5 + ta_vsellt109 * (-1.5) + ta_vsellt116 * 0.5) * ta_sub117 + (ta_vsellt88 + ta_vsellt99 * (-2.5) + ta_vsellt109 * 2 + ta_vsellt116 * (-0.5))) * ta_sub117;
    point ta_rgb = (ta_vscale118 + (ta_vscale89 + ta_vsellt109 * 0.5)) * ta_sub117 + ta_vsellt99;
    color ta_color = color(xcomp(ta_rgb), ycomp(ta_rgb), zcomp(ta_rgb));
    Oi = Os;
    Ci = Os * ta_color;
}
