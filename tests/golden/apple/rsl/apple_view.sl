/* texanim view shader (exact mode: the reference noise): generated, do not edit.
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

surface apple_view(
    float ntime = 0)
{
    /* The reference camera: perspective, eye (0, 0, 4), fov 35, onto the sphere of radius 1.
     * P is the window coordinate; along (sx, sy, -1), with q = sx^2 + sy^2,
     * (1 + q) s^2 - 2 D s + D^2 - r^2 = 0 and its discriminant r^2 - q (D^2 - r^2)
     * (a miss where negative); the eye is outside: the nearer root
     * s = (D^2 - r^2) / (D + sqrt), z = (D sqrt + r^2) / (D + sqrt). */
    point apple_w55 = transform("shader", P);
    float apple_sx56 = xcomp(apple_w55) * 0.3152987888789835;
    float apple_sy57 = ycomp(apple_w55) * 0.3152987888789835;
    float apple_q58 = apple_sx56 * apple_sx56 + apple_sy57 * apple_sy57;
    float apple_disc59 = 1 - apple_q58 * 15;
    float apple_sq60 = sqrt(max(apple_disc59, 0));
    float apple_s61 = 15 / (4 + apple_sq60);
    point apple_P = point(apple_s61 * apple_sx56, apple_s61 * apple_sy57, (4 * apple_sq60 + 1) / (4 + apple_sq60));
    float apple_hit62 = apple_disc59 < 0 ? 0 : 1;
    float apple_nx63 = xcomp(apple_P) / 1;
    float apple_ny64 = ycomp(apple_P) / 1;
    float apple_nz65 = zcomp(apple_P) / 1;
    point apple_vadd66 = apple_P * 2.5 + point(0.5, 0.2, 0.37);
    point apple_vscale67 = apple_vadd66 * 2;
    point apple_vscale68 = apple_vadd66 * 4;
    float apple_add69 = apple_snoise5(xcomp(apple_vadd66), ycomp(apple_vadd66), zcomp(apple_vadd66), 0) + 0.5 * apple_snoise5(xcomp(apple_vscale67), ycomp(apple_vscale67), zcomp(apple_vscale67), 1) + 0.25 * apple_snoise5(xcomp(apple_vscale68), ycomp(apple_vscale68), zcomp(apple_vscale68), 2);
    point apple_vscale70 = apple_vadd66 * 8;
    point apple_vscale71 = apple_vadd66 * 16;
    point apple_vadd72 = apple_P * 3 + point(0, 0, 0.11);
    point apple_vscale73 = apple_vadd72 * 2;
    point apple_vscale74 = apple_vadd72 * 4;
    float apple_add75 = abs(apple_snoise5(xcomp(apple_vadd72), ycomp(apple_vadd72), zcomp(apple_vadd72), 0)) + 0.5 * abs(apple_snoise5(xcomp(apple_vscale73), ycomp(apple_vscale73), zcomp(apple_vscale73), 1)) + 0.25 * abs(apple_snoise5(xcomp(apple_vscale74), ycomp(apple_vscale74), zcomp(apple_vscale74), 2));
    point apple_vscale76 = apple_vadd72 * 8;
    float apple_add77 = 0.5 + 0.5 * sin(min(max(14 * (xcomp(apple_P) * xcomp(point(0, 1, 0)) + ycomp(apple_P) * ycomp(point(0, 1, 0)) + zcomp(apple_P) * zcomp(point(0, 1, 0)) + 0.3 * (apple_add75 + 0.125 * abs(apple_snoise5(xcomp(apple_vscale76), ycomp(apple_vscale76), zcomp(apple_vscale76), 3)))), (-1e+15)), 1e+15));
    float apple_add78 = 0.5 + 0.6 * (apple_add69 + 0.125 * apple_snoise5(xcomp(apple_vscale70), ycomp(apple_vscale70), zcomp(apple_vscale70), 3) + 0.0625 * apple_snoise5(xcomp(apple_vscale71), ycomp(apple_vscale71), zcomp(apple_vscale71), 4)) + 0.3 * apple_add77;
    float apple_mul79 = 3 * min(max(0.77 * apple_add78, 0), 1);
    float apple_min80 = min(floor(apple_mul79), 2);
    uniform float apple_mul81 = min(max(ntime, 0), 1) * 2;
    uniform float apple_clamp82 = min(max(floor(apple_mul81), 0), 1);
    uniform float apple_sub83 = apple_mul81 - apple_clamp82;
    uniform point apple_vmix84 = point(apple_clamp82 < 0.5 ? 0.3 : 0.75, apple_clamp82 < 0.5 ? 0.55 : 0.65, apple_clamp82 < 0.5 ? 0.1 : 0.1) * (1 - apple_sub83) + point(apple_clamp82 < 0.5 ? 0.75 : 0.6, apple_clamp82 < 0.5 ? 0.65 : 0.05, apple_clamp82 < 0.5 ? 0.1 : 0.03) * apple_sub83;
    uniform point apple_vmix85 = point(apple_clamp82 < 0.5 ? 0.45 : 0.85, apple_clamp82 < 0.5 ? 0.7 : 0.75, apple_clamp82 < 0.5 ? 0.15 : 0.2) * (1 - apple_sub83) + point(apple_clamp82 < 0.5 ? 0.85 : 0.8, apple_clamp82 < 0.5 ? 0.75 : 0.15, apple_clamp82 < 0.5 ? 0.2 : 0.05) * apple_sub83;
    point apple_vsellt86 = apple_min80 < 2 ? apple_vmix84 : apple_vmix85;
    point apple_vsellt87 = apple_min80 < 1 ? point(apple_clamp82 < 0.5 ? 0.15 : 0.5, apple_clamp82 < 0.5 ? 0.35 : 0.45, apple_clamp82 < 0.5 ? 0.05 : 0.05) * (1 - apple_sub83) + point(apple_clamp82 < 0.5 ? 0.5 : 0.35, apple_clamp82 < 0.5 ? 0.45 : 0.02, apple_clamp82 < 0.5 ? 0.05 : 0.02) * apple_sub83 : apple_vsellt86;
    point apple_vsellt88 = apple_min80 < 2 ? apple_vmix85 : point(apple_clamp82 < 0.5 ? 0.6 : 0.9, apple_clamp82 < 0.5 ? 0.8 : 0.85, apple_clamp82 < 0.5 ? 0.3 : 0.4) * (1 - apple_sub83) + point(apple_clamp82 < 0.5 ? 0.9 : 0.9, apple_clamp82 < 0.5 ? 0.85 : 0.45, apple_clamp82 < 0.5 ? 0.4 : 0.2) * apple_sub83;
    point apple_rgb = (apple_vsellt87 * (-1) + (apple_min80 < 1 ? apple_vmix84 : apple_vsellt88)) * (apple_mul79 - apple_min80) + apple_vsellt87;
    color apple_color = color(xcomp(apple_rgb), ycomp(apple_rgb), zcomp(apple_rgb));
    Oi = Os;
    if (apple_hit62 > 0.5) {
        /* Lambert: ambient + (1 - ambient) max(0, N . L) */
        Ci = Os * (apple_color * (0.2 + 0.8 * max(0, apple_nx63 * (-0.48507125007266594) + apple_ny64 * 0.48507125007266594 + apple_nz65 * 0.7276068751089989)));
    } else {
        Ci = Os * color(0, 0, 0);
    }
}
