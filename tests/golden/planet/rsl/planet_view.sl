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
    /* The reference camera: orthographic, down -z from z = 4 onto the sphere of radius 1.
     * b^2 - c = r^2 - x^2 - y^2; the nearer root oz - sqrt if it is not
     * behind the origin, else the farther oz + sqrt, else a miss. */
    point ta_w55 = transform("shader", P);
    float ta_x56 = xcomp(ta_w55);
    float ta_y57 = ycomp(ta_w55);
    float ta_disc58 = 1 - (ta_x56 * ta_x56 + ta_y57 * ta_y57);
    float ta_sq59 = sqrt(max(ta_disc58, 0));
    float ta_z60 = 4 < ta_sq59 ? -ta_sq59 : ta_sq59;
    float ta_hit61 = ta_disc58 < 0 ? 0 : (4 + ta_sq59 < 0 ? 0 : 1);
    point ta_P = point(ta_x56, ta_y57, ta_z60);
    float ta_nx62 = xcomp(ta_P) / 1;
    float ta_ny63 = ycomp(ta_P) / 1;
    float ta_nz64 = zcomp(ta_P) / 1;
    uniform float ta_clamp65 = min(max(ntime, 0), 1);
    point ta_vadd66 = ta_P * 1.5 + point(0.3, 0.1, 0.7);
    uniform float ta_add67 = 0.5 + 0.2 * ta_clamp65;
    point ta_vscale68 = ta_vadd66 * 2;
    uniform float ta_mul69 = ta_add67 * ta_add67;
    point ta_vscale70 = ta_vadd66 * 4;
    float ta_add71 = ta_snoise5(xcomp(ta_vadd66), ycomp(ta_vadd66), zcomp(ta_vadd66), 0) + ta_add67 * ta_snoise5(xcomp(ta_vscale68), ycomp(ta_vscale68), zcomp(ta_vscale68), 1) + ta_mul69 * ta_snoise5(xcomp(ta_vscale70), ycomp(ta_vscale70), zcomp(ta_vscale70), 2);
    uniform float ta_mul72 = ta_mul69 * ta_add67;
    point ta_vscale73 = ta_vadd66 * 8;
    uniform float ta_mul74 = ta_mul72 * ta_add67;
    point ta_vscale75 = ta_vadd66 * 16;
    uniform float ta_mul76 = ta_mul74 * ta_add67;
    point ta_vscale77 = ta_vadd66 * 32;
    float ta_add78 = ta_add71 + ta_mul72 * ta_snoise5(xcomp(ta_vscale73), ycomp(ta_vscale73), zcomp(ta_vscale73), 3) + ta_mul74 * ta_snoise5(xcomp(ta_vscale75), ycomp(ta_vscale75), zcomp(ta_vscale75), 4) + ta_mul76 * ta_snoise5(xcomp(ta_vscale77), ycomp(ta_vscale77), zcomp(ta_vscale77), 5);
    uniform float ta_mul79 = ta_mul76 * ta_add67;
    point ta_vscale80 = ta_vadd66 * 64;
    point ta_vscale81 = ta_vadd66 * 128;
    float ta_mul82 = 0.5 * (2.5 + (-1.25) * pow(ta_clamp65, 2)) * (ta_add78 + ta_mul79 * ta_snoise5(xcomp(ta_vscale80), ycomp(ta_vscale80), zcomp(ta_vscale80), 6) + ta_mul79 * ta_add67 * ta_snoise5(xcomp(ta_vscale81), ycomp(ta_vscale81), zcomp(ta_vscale81), 7));
    float ta_mul83 = 8 * min(max(0.5 + ta_mul82, 0), 1);
    float ta_min84 = min(floor(ta_mul83), 7);
    point ta_vsellt85 = ta_min84 < 1 ? point(0.01, 0.02, 0.15) : point(0.01, 0.06, 0.3);
    point ta_vsellt86 = ta_min84 < 3 ? point(0.02, 0.15, 0.45) : point(0.08, 0.35, 0.6);
    point ta_vsellt87 = ta_min84 < 2 ? ta_vsellt85 : ta_vsellt86;
    point ta_vsellt88 = ta_min84 < 5 ? point(0.76, 0.7, 0.45) : point(0.15, 0.45, 0.1);
    point ta_vsellt89 = ta_min84 < 7 ? point(0.05, 0.28, 0.05) : point(0.4, 0.3, 0.2);
    point ta_vsellt90 = ta_min84 < 6 ? ta_vsellt88 : ta_vsellt89;
    point ta_vsellt91 = ta_min84 < 4 ? ta_vsellt87 : ta_vsellt90;
    point ta_vsellt92 = ta_min84 < 1 ? point(0.01, 0.06, 0.3) : point(0.02, 0.15, 0.45);
    point ta_vsellt93 = ta_min84 < 3 ? point(0.08, 0.35, 0.6) : point(0.76, 0.7, 0.45);
    point ta_vsellt94 = ta_min84 < 2 ? ta_vsellt92 : ta_vsellt93;
    point ta_vsellt95 = ta_min84 < 5 ? point(0.15, 0.45, 0.1) : point(0.05, 0.28, 0.05);
    point ta_vsellt96 = ta_min84 < 7 ? point(0.4, 0.3, 0.2) : point(0.95, 0.95, 0.95);
    point ta_vsellt97 = ta_min84 < 6 ? ta_vsellt95 : ta_vsellt96;
    point ta_rgb = (ta_vsellt91 * (-1) + (ta_min84 < 4 ? ta_vsellt94 : ta_vsellt97)) * (ta_mul83 - ta_min84) + ta_vsellt91;
    color ta_color = color(xcomp(ta_rgb), ycomp(ta_rgb), zcomp(ta_rgb));
    Oi = Os;
    if (ta_hit61 > 0.5) {
        /* Lambert: ambient + (1 - ambient) max(0, N . L) */
        Ci = Os * (ta_color * (0.15 + 0.85 * max(0, ta_nx62 * (-0.5773502691896258) + ta_ny63 * 0.5773502691896258 + ta_nz64 * 0.5773502691896258)));
    } else {
        Ci = Os * color(0, 0, 0);
    }
}
