/* texanim surface shader (exact mode: the reference noise): generated, do not edit.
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

surface ta_surface(
    float ntime = 0)
{
    point ta_P = transform("shader", P);
    point ta_vadd55 = ta_P * 2.5 + point(0.5, 0.2, 0.37);
    point ta_vscale56 = ta_vadd55 * 2;
    point ta_vscale57 = ta_vadd55 * 4;
    float ta_add58 = ta_snoise5(xcomp(ta_vadd55), ycomp(ta_vadd55), zcomp(ta_vadd55), 0) + 0.5 * ta_snoise5(xcomp(ta_vscale56), ycomp(ta_vscale56), zcomp(ta_vscale56), 1) + 0.25 * ta_snoise5(xcomp(ta_vscale57), ycomp(ta_vscale57), zcomp(ta_vscale57), 2);
    point ta_vscale59 = ta_vadd55 * 8;
    point ta_vscale60 = ta_vadd55 * 16;
    point ta_vadd61 = ta_P * 3 + point(0, 0, 0.11);
    point ta_vscale62 = ta_vadd61 * 2;
    point ta_vscale63 = ta_vadd61 * 4;
    float ta_add64 = abs(ta_snoise5(xcomp(ta_vadd61), ycomp(ta_vadd61), zcomp(ta_vadd61), 0)) + 0.5 * abs(ta_snoise5(xcomp(ta_vscale62), ycomp(ta_vscale62), zcomp(ta_vscale62), 1)) + 0.25 * abs(ta_snoise5(xcomp(ta_vscale63), ycomp(ta_vscale63), zcomp(ta_vscale63), 2));
    point ta_vscale65 = ta_vadd61 * 8;
    float ta_add66 = 0.5 + 0.5 * sin(min(max(14 * (xcomp(ta_P) * xcomp(point(0, 1, 0)) + ycomp(ta_P) * ycomp(point(0, 1, 0)) + zcomp(ta_P) * zcomp(point(0, 1, 0)) + 0.3 * (ta_add64 + 0.125 * abs(ta_snoise5(xcomp(ta_vscale65), ycomp(ta_vscale65), zcomp(ta_vscale65), 3)))), (-1e+15)), 1e+15));
    float ta_add67 = 0.5 + 0.6 * (ta_add58 + 0.125 * ta_snoise5(xcomp(ta_vscale59), ycomp(ta_vscale59), zcomp(ta_vscale59), 3) + 0.0625 * ta_snoise5(xcomp(ta_vscale60), ycomp(ta_vscale60), zcomp(ta_vscale60), 4)) + 0.3 * ta_add66;
    float ta_mul68 = 3 * min(max(0.77 * ta_add67, 0), 1);
    float ta_min69 = min(floor(ta_mul68), 2);
    uniform float ta_mul70 = min(max(ntime, 0), 1) * 2;
    uniform float ta_clamp71 = min(max(floor(ta_mul70), 0), 1);
    uniform float ta_sub72 = ta_mul70 - ta_clamp71;
    uniform point ta_vmix73 = point(ta_clamp71 < 0.5 ? 0.3 : 0.75, ta_clamp71 < 0.5 ? 0.55 : 0.65, ta_clamp71 < 0.5 ? 0.1 : 0.1) * (1 - ta_sub72) + point(ta_clamp71 < 0.5 ? 0.75 : 0.6, ta_clamp71 < 0.5 ? 0.65 : 0.05, ta_clamp71 < 0.5 ? 0.1 : 0.03) * ta_sub72;
    uniform point ta_vmix74 = point(ta_clamp71 < 0.5 ? 0.45 : 0.85, ta_clamp71 < 0.5 ? 0.7 : 0.75, ta_clamp71 < 0.5 ? 0.15 : 0.2) * (1 - ta_sub72) + point(ta_clamp71 < 0.5 ? 0.85 : 0.8, ta_clamp71 < 0.5 ? 0.75 : 0.15, ta_clamp71 < 0.5 ? 0.2 : 0.05) * ta_sub72;
    point ta_vsellt75 = ta_min69 < 2 ? ta_vmix73 : ta_vmix74;
    point ta_vsellt76 = ta_min69 < 1 ? point(ta_clamp71 < 0.5 ? 0.15 : 0.5, ta_clamp71 < 0.5 ? 0.35 : 0.45, ta_clamp71 < 0.5 ? 0.05 : 0.05) * (1 - ta_sub72) + point(ta_clamp71 < 0.5 ? 0.5 : 0.35, ta_clamp71 < 0.5 ? 0.45 : 0.02, ta_clamp71 < 0.5 ? 0.05 : 0.02) * ta_sub72 : ta_vsellt75;
    point ta_vsellt77 = ta_min69 < 2 ? ta_vmix74 : point(ta_clamp71 < 0.5 ? 0.6 : 0.9, ta_clamp71 < 0.5 ? 0.8 : 0.85, ta_clamp71 < 0.5 ? 0.3 : 0.4) * (1 - ta_sub72) + point(ta_clamp71 < 0.5 ? 0.9 : 0.9, ta_clamp71 < 0.5 ? 0.85 : 0.45, ta_clamp71 < 0.5 ? 0.4 : 0.2) * ta_sub72;
    point ta_rgb = (ta_vsellt76 * (-1) + (ta_min69 < 1 ? ta_vmix73 : ta_vsellt77)) * (ta_mul68 - ta_min69) + ta_vsellt76;
    color ta_color = color(xcomp(ta_rgb), ycomp(ta_rgb), zcomp(ta_rgb));
    Oi = Os;
    Ci = Os * ta_color;
}
