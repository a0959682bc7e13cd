/* texanim surface shader (exact mode: the reference noise): generated, do not edit.
 * ntime is the normalised time in [0,1]; IR vectors are points. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
float apple_perm0(float apple_v6)
{
    float apple_imod7 = apple_v6 - 289 * floor((apple_v6 + 0.5) / 289);
    float apple_mul8 = (34 * apple_imod7 + 10) * apple_imod7;
    return apple_mul8 - 289 * floor((apple_mul8 + 0.5) / 289);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
float apple_fade1(float apple_t10)
{
    return apple_t10 * apple_t10 * apple_t10 * (apple_t10 * (apple_t10 * 6 - 15) + 10);
}

/* a + t (b - a) */
float apple_lerp2(float apple_t12; float apple_a13; float apple_b14)
{
    return apple_a13 + apple_t12 * (apple_b14 - apple_a13);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
float apple_cell3(float apple_v16; float apple_sm17)
{
    float apple_add18 = floor(apple_v16) + apple_sm17;
    float apple_sub19 = apple_add18 - 289 * floor(apple_add18 * 0.0034602076124567475);
    float apple_sellt20 = apple_sub19 < 0 ? apple_sub19 + 289 : apple_sub19;
    return apple_sellt20 < 288.5 ? apple_sellt20 : apple_sellt20 - 289;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
float apple_grad4(float apple_h22; float apple_x23; float apple_y24; float apple_z25)
{
    float apple_imod26 = apple_h22 - 16 * floor((apple_h22 + 0.5) / 16);
    float apple_imod27 = apple_imod26 - 2 * floor((apple_imod26 + 0.5) / 2);
    float apple_sellt28 = apple_imod26 < 7.5 ? apple_x23 : apple_y24;
    float apple_floor29 = floor(apple_imod26 * 0.5);
    float apple_sellt30 = apple_imod26 < 3.5 ? apple_y24 : (apple_imod26 < 11.5 ? apple_z25 : (apple_imod27 < 0.5 ? apple_x23 : apple_z25));
    return (apple_imod27 < 0.5 ? apple_sellt28 : -apple_sellt28) + (apple_floor29 - 2 * floor((apple_floor29 + 0.5) / 2) < 0.5 ? apple_sellt30 : -apple_sellt30);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
float apple_snoise5(float apple_x32; float apple_y33; float apple_z34; float apple_sm35)
{
    float apple_sub36 = apple_z34 - floor(apple_z34);
    float apple_sub37 = apple_y33 - floor(apple_y33);
    float apple_fade38 = apple_fade1(apple_sub37);
    float apple_sub39 = apple_x32 - floor(apple_x32);
    float apple_fade40 = apple_fade1(apple_sub39);
    float apple_cell41 = apple_cell3(apple_x32, apple_sm35);
    float apple_cell42 = apple_cell3(apple_y33, apple_sm35);
    float apple_add43 = apple_perm0(apple_cell41) + apple_cell42;
    float apple_cell44 = apple_cell3(apple_z34, apple_sm35);
    float apple_add45 = apple_perm0(apple_add43) + apple_cell44;
    float apple_add46 = apple_perm0(apple_cell41 + 1) + apple_cell42;
    float apple_add47 = apple_perm0(apple_add46) + apple_cell44;
    float apple_sub48 = apple_sub39 - 1;
    float apple_add49 = apple_perm0(apple_add43 + 1) + apple_cell44;
    float apple_sub50 = apple_sub37 - 1;
    float apple_add51 = apple_perm0(apple_add46 + 1) + apple_cell44;
    float apple_sub52 = apple_sub36 - 1;
    float apple_lerp53 = apple_lerp2(apple_fade38, apple_lerp2(apple_fade40, apple_grad4(apple_perm0(apple_add45 + 1), apple_sub39, apple_sub37, apple_sub52), apple_grad4(apple_perm0(apple_add47 + 1), apple_sub48, apple_sub37, apple_sub52)), apple_lerp2(apple_fade40, apple_grad4(apple_perm0(apple_add49 + 1), apple_sub39, apple_sub50, apple_sub52), apple_grad4(apple_perm0(apple_add51 + 1), apple_sub48, apple_sub50, apple_sub52)));
    return 0.96 * apple_lerp2(apple_fade1(apple_sub36), apple_lerp2(apple_fade38, apple_lerp2(apple_fade40, apple_grad4(apple_perm0(apple_add45), apple_sub39, apple_sub37, apple_sub36), apple_grad4(apple_perm0(apple_add47), apple_sub48, apple_sub37, apple_sub36)), apple_lerp2(apple_fade40, apple_grad4(apple_perm0(apple_add49), apple_sub39, apple_sub50, apple_sub36), apple_grad4(apple_perm0(apple_add51), apple_sub48, apple_sub50, apple_sub36))), apple_lerp53);
}

surface apple_surface(
    float ntime = 0)
{
    point apple_P = transform("shader", P);
    point apple_vadd55 = apple_P * 2.5 + point(0.5, 0.2, 0.37);
    point apple_vscale56 = apple_vadd55 * 2;
    point apple_vscale57 = apple_vadd55 * 4;
    float apple_add58 = apple_snoise5(xcomp(apple_vadd55), ycomp(apple_vadd55), zcomp(apple_vadd55), 0) + 0.5 * apple_snoise5(xcomp(apple_vscale56), ycomp(apple_vscale56), zcomp(apple_vscale56), 1) + 0.25 * apple_snoise5(xcomp(apple_vscale57), ycomp(apple_vscale57), zcomp(apple_vscale57), 2);
    point apple_vscale59 = apple_vadd55 * 8;
    point apple_vscale60 = apple_vadd55 * 16;
    point apple_vadd61 = apple_P * 3 + point(0, 0, 0.11);
    point apple_vscale62 = apple_vadd61 * 2;
    point apple_vscale63 = apple_vadd61 * 4;
    float apple_add64 = abs(apple_snoise5(xcomp(apple_vadd61), ycomp(apple_vadd61), zcomp(apple_vadd61), 0)) + 0.5 * abs(apple_snoise5(xcomp(apple_vscale62), ycomp(apple_vscale62), zcomp(apple_vscale62), 1)) + 0.25 * abs(apple_snoise5(xcomp(apple_vscale63), ycomp(apple_vscale63), zcomp(apple_vscale63), 2));
    point apple_vscale65 = apple_vadd61 * 8;
    float apple_add66 = 0.5 + 0.5 * sin(min(max(14 * (xcomp(apple_P) * xcomp(point(0, 1, 0)) + ycomp(apple_P) * ycomp(point(0, 1, 0)) + zcomp(apple_P) * zcomp(point(0, 1, 0)) + 0.3 * (apple_add64 + 0.125 * abs(apple_snoise5(xcomp(apple_vscale65), ycomp(apple_vscale65), zcomp(apple_vscale65), 3)))), (-1e+15)), 1e+15));
    float apple_add67 = 0.5 + 0.6 * (apple_add58 + 0.125 * apple_snoise5(xcomp(apple_vscale59), ycomp(apple_vscale59), zcomp(apple_vscale59), 3) + 0.0625 * apple_snoise5(xcomp(apple_vscale60), ycomp(apple_vscale60), zcomp(apple_vscale60), 4)) + 0.3 * apple_add66;
    float apple_mul68 = 3 * min(max(0.77 * apple_add67, 0), 1);
    float apple_min69 = min(floor(apple_mul68), 2);
    uniform float apple_mul70 = min(max(ntime, 0), 1) * 2;
    uniform float apple_clamp71 = min(max(floor(apple_mul70), 0), 1);
    uniform float apple_sub72 = apple_mul70 - apple_clamp71;
    uniform point apple_vmix73 = point(apple_clamp71 < 0.5 ? 0.3 : 0.75, apple_clamp71 < 0.5 ? 0.55 : 0.65, apple_clamp71 < 0.5 ? 0.1 : 0.1) * (1 - apple_sub72) + point(apple_clamp71 < 0.5 ? 0.75 : 0.6, apple_clamp71 < 0.5 ? 0.65 : 0.05, apple_clamp71 < 0.5 ? 0.1 : 0.03) * apple_sub72;
    uniform point apple_vmix74 = point(apple_clamp71 < 0.5 ? 0.45 : 0.85, apple_clamp71 < 0.5 ? 0.7 : 0.75, apple_clamp71 < 0.5 ? 0.15 : 0.2) * (1 - apple_sub72) + point(apple_clamp71 < 0.5 ? 0.85 : 0.8, apple_clamp71 < 0.5 ? 0.75 : 0.15, apple_clamp71 < 0.5 ? 0.2 : 0.05) * apple_sub72;
    point apple_vsellt75 = apple_min69 < 2 ? apple_vmix73 : apple_vmix74;
    point apple_vsellt76 = apple_min69 < 1 ? point(apple_clamp71 < 0.5 ? 0.15 : 0.5, apple_clamp71 < 0.5 ? 0.35 : 0.45, apple_clamp71 < 0.5 ? 0.05 : 0.05) * (1 - apple_sub72) + point(apple_clamp71 < 0.5 ? 0.5 : 0.35, apple_clamp71 < 0.5 ? 0.45 : 0.02, apple_clamp71 < 0.5 ? 0.05 : 0.02) * apple_sub72 : apple_vsellt75;
    point apple_vsellt77 = apple_min69 < 2 ? apple_vmix74 : point(apple_clamp71 < 0.5 ? 0.6 : 0.9, apple_clamp71 < 0.5 ? 0.8 : 0.85, apple_clamp71 < 0.5 ? 0.3 : 0.4) * (1 - apple_sub72) + point(apple_clamp71 < 0.5 ? 0.9 : 0.9, apple_clamp71 < 0.5 ? 0.85 : 0.45, apple_clamp71 < 0.5 ? 0.4 : 0.2) * apple_sub72;
    point apple_rgb = (apple_vsellt76 * (-1) + (apple_min69 < 1 ? apple_vmix73 : apple_vsellt77)) * (apple_mul68 - apple_min69) + apple_vsellt76;
    color apple_color = color(xcomp(apple_rgb), ycomp(apple_rgb), zcomp(apple_rgb));
    Oi = Os;
    Ci = Os * apple_color;
}
