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
    /* The reference camera: perspective, eye (0, 0, 4), fov 35, onto the sphere of radius 1.
     * P is the window coordinate; along (sx, sy, -1), with q = sx^2 + sy^2,
     * (1 + q) s^2 - 2 D s + D^2 - r^2 = 0 and its discriminant r^2 - q (D^2 - r^2)
     * (a miss where negative); the eye is outside: the nearer root
     * s = (D^2 - r^2) / (D + sqrt), z = (D sqrt + r^2) / (D + sqrt). */
    point ta_w55 = transform("shader", P);
    float ta_sx56 = xcomp(ta_w55) * 0.3152987888789835;
    float ta_sy57 = ycomp(ta_w55) * 0.3152987888789835;
    float ta_q58 = ta_sx56 * ta_sx56 + ta_sy57 * ta_sy57;
    float ta_disc59 = 1 - ta_q58 * 15;
    float ta_sq60 = sqrt(max(ta_disc59, 0));
    float ta_s61 = 15 / (4 + ta_sq60);
    point ta_P = point(ta_s61 * ta_sx56, ta_s61 * ta_sy57, (4 * ta_sq60 + 1) / (4 + ta_sq60));
    float ta_hit62 = ta_disc59 < 0 ? 0 : 1;
    float ta_nx63 = xcomp(ta_P) / 1;
    float ta_ny64 = ycomp(ta_P) / 1;
    float ta_nz65 = zcomp(ta_P) / 1;
    point ta_vadd66 = ta_P * 2.5 + point(0.5, 0.2, 0.37);
    point ta_vscale67 = ta_vadd66 * 2;
    point ta_vscale68 = ta_vadd66 * 4;
    float ta_add69 = ta_snoise5(xcomp(ta_vadd66), ycomp(ta_vadd66), zcomp(ta_vadd66), 0) + 0.5 * ta_snoise5(xcomp(ta_vscale67), ycomp(ta_vscale67), zcomp(ta_vscale67), 1) + 0.25 * ta_snoise5(xcomp(ta_vscale68), ycomp(ta_vscale68), zcomp(ta_vscale68), 2);
    point ta_vscale70 = ta_vadd66 * 8;
    point ta_vscale71 = ta_vadd66 * 16;
    point ta_vadd72 = ta_P * 3 + point(0, 0, 0.11);
    point ta_vscale73 = ta_vadd72 * 2;
    point ta_vscale74 = ta_vadd72 * 4;
    float ta_add75 = abs(ta_snoise5(xcomp(ta_vadd72), ycomp(ta_vadd72), zcomp(ta_vadd72), 0)) + 0.5 * abs(ta_snoise5(xcomp(ta_vscale73), ycomp(ta_vscale73), zcomp(ta_vscale73), 1)) + 0.25 * abs(ta_snoise5(xcomp(ta_vscale74), ycomp(ta_vscale74), zcomp(ta_vscale74), 2));
    point ta_vscale76 = ta_vadd72 * 8;
    float ta_add77 = 0.5 + 0.5 * sin(min(max(14 * (xcomp(ta_P) * xcomp(point(0, 1, 0)) + ycomp(ta_P) * ycomp(point(0, 1, 0)) + zcomp(ta_P) * zcomp(point(0, 1, 0)) + 0.3 * (ta_add75 + 0.125 * abs(ta_snoise5(xcomp(ta_vscale76), ycomp(ta_vscale76), zcomp(ta_vscale76), 3)))), (-1e+15)), 1e+15));
    float ta_add78 = 0.5 + 0.6 * (ta_add69 + 0.125 * ta_snoise5(xcomp(ta_vscale70), ycomp(ta_vscale70), zcomp(ta_vscale70), 3) + 0.0625 * ta_snoise5(xcomp(ta_vscale71), ycomp(ta_vscale71), zcomp(ta_vscale71), 4)) + 0.3 * ta_add77;
    float ta_mul79 = 3 * min(max(0.77 * ta_add78, 0), 1);
    float ta_min80 = min(floor(ta_mul79), 2);
    uniform float ta_mul81 = min(max(ntime, 0), 1) * 2;
    uniform float ta_clamp82 = min(max(floor(ta_mul81), 0), 1);
    uniform float ta_sub83 = ta_mul81 - ta_clamp82;
    uniform point ta_vmix84 = point(ta_clamp82 < 0.5 ? 0.3 : 0.75, ta_clamp82 < 0.5 ? 0.55 : 0.65, ta_clamp82 < 0.5 ? 0.1 : 0.1) * (1 - ta_sub83) + point(ta_clamp82 < 0.5 ? 0.75 : 0.6, ta_clamp82 < 0.5 ? 0.65 : 0.05, ta_clamp82 < 0.5 ? 0.1 : 0.03) * ta_sub83;
    uniform point ta_vmix85 = point(ta_clamp82 < 0.5 ? 0.45 : 0.85, ta_clamp82 < 0.5 ? 0.7 : 0.75, ta_clamp82 < 0.5 ? 0.15 : 0.2) * (1 - ta_sub83) + point(ta_clamp82 < 0.5 ? 0.85 : 0.8, ta_clamp82 < 0.5 ? 0.75 : 0.15, ta_clamp82 < 0.5 ? 0.2 : 0.05) * ta_sub83;
    point ta_vsellt86 = ta_min80 < 2 ? ta_vmix84 : ta_vmix85;
    point ta_vsellt87 = ta_min80 < 1 ? point(ta_clamp82 < 0.5 ? 0.15 : 0.5, ta_clamp82 < 0.5 ? 0.35 : 0.45, ta_clamp82 < 0.5 ? 0.05 : 0.05) * (1 - ta_sub83) + point(ta_clamp82 < 0.5 ? 0.5 : 0.35, ta_clamp82 < 0.5 ? 0.45 : 0.02, ta_clamp82 < 0.5 ? 0.05 : 0.02) * ta_sub83 : ta_vsellt86;
    point ta_vsellt88 = ta_min80 < 2 ? ta_vmix85 : point(ta_clamp82 < 0.5 ? 0.6 : 0.9, ta_clamp82 < 0.5 ? 0.8 : 0.85, ta_clamp82 < 0.5 ? 0.3 : 0.4) * (1 - ta_sub83) + point(ta_clamp82 < 0.5 ? 0.9 : 0.9, ta_clamp82 < 0.5 ? 0.85 : 0.45, ta_clamp82 < 0.5 ? 0.4 : 0.2) * ta_sub83;
    point ta_rgb = (ta_vsellt87 * (-1) + (ta_min80 < 1 ? ta_vmix84 : ta_vsellt88)) * (ta_mul79 - ta_min80) + ta_vsellt87;
    color ta_color = color(xcomp(ta_rgb), ycomp(ta_rgb), zcomp(ta_rgb));
    Oi = Os;
    if (ta_hit62 > 0.5) {
        /* Lambert: ambient + (1 - ambient) max(0, N . L) */
        Ci = Os * (ta_color * (0.2 + 0.8 * max(0, ta_nx63 * (-0.48507125007266594) + ta_ny64 * 0.48507125007266594 + ta_nz65 * 0.7276068751089989)));
    } else {
        Ci = Os * color(0, 0, 0);
    }
}
