/* texanim surface shader (exact mode: the reference noise): generated, do not edit.
 * ntime is the normalised time in [0,1]; IR vectors are points. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
float lens_perm0(float lens_v6)
{
    float lens_imod7 = lens_v6 - 289 * floor((lens_v6 + 0.5) / 289);
    float lens_mul8 = (34 * lens_imod7 + 10) * lens_imod7;
    return lens_mul8 - 289 * floor((lens_mul8 + 0.5) / 289);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
float lens_fade1(float lens_t10)
{
    return lens_t10 * lens_t10 * lens_t10 * (lens_t10 * (lens_t10 * 6 - 15) + 10);
}

/* a + t (b - a) */
float lens_lerp2(float lens_t12; float lens_a13; float lens_b14)
{
    return lens_a13 + lens_t12 * (lens_b14 - lens_a13);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
float lens_cell3(float lens_v16; float lens_sm17)
{
    float lens_add18 = floor(lens_v16) + lens_sm17;
    float lens_sub19 = lens_add18 - 289 * floor(lens_add18 * 0.0034602076124567475);
    float lens_sellt20 = lens_sub19 < 0 ? lens_sub19 + 289 : lens_sub19;
    return lens_sellt20 < 288.5 ? lens_sellt20 : lens_sellt20 - 289;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
float lens_grad4(float lens_h22; float lens_x23; float lens_y24; float lens_z25)
{
    float lens_imod26 = lens_h22 - 16 * floor((lens_h22 + 0.5) / 16);
    float lens_imod27 = lens_imod26 - 2 * floor((lens_imod26 + 0.5) / 2);
    float lens_sellt28 = lens_imod26 < 7.5 ? lens_x23 : lens_y24;
    float lens_floor29 = floor(lens_imod26 * 0.5);
    float lens_sellt30 = lens_imod26 < 3.5 ? lens_y24 : (lens_imod26 < 11.5 ? lens_z25 : (lens_imod27 < 0.5 ? lens_x23 : lens_z25));
    return (lens_imod27 < 0.5 ? lens_sellt28 : -lens_sellt28) + (lens_floor29 - 2 * floor((lens_floor29 + 0.5) / 2) < 0.5 ? lens_sellt30 : -lens_sellt30);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
float lens_snoise5(float lens_x32; float lens_y33; float lens_z34; float lens_sm35)
{
    float lens_sub36 = lens_z34 - floor(lens_z34);
    float lens_sub37 = lens_y33 - floor(lens_y33);
    float lens_fade38 = lens_fade1(lens_sub37);
    float lens_sub39 = lens_x32 - floor(lens_x32);
    float lens_fade40 = lens_fade1(lens_sub39);
    float lens_cell41 = lens_cell3(lens_x32, lens_sm35);
    float lens_cell42 = lens_cell3(lens_y33, lens_sm35);
    float lens_add43 = lens_perm0(lens_cell41) + lens_cell42;
    float lens_cell44 = lens_cell3(lens_z34, lens_sm35);
    float lens_add45 = lens_perm0(lens_add43) + lens_cell44;
    float lens_add46 = lens_perm0(lens_cell41 + 1) + lens_cell42;
    float lens_add47 = lens_perm0(lens_add46) + lens_cell44;
    float lens_sub48 = lens_sub39 - 1;
    float lens_add49 = lens_perm0(lens_add43 + 1) + lens_cell44;
    float lens_sub50 = lens_sub37 - 1;
    float lens_add51 = lens_perm0(lens_add46 + 1) + lens_cell44;
    float lens_sub52 = lens_sub36 - 1;
    float lens_lerp53 = lens_lerp2(lens_fade38, lens_lerp2(lens_fade40, lens_grad4(lens_perm0(lens_add45 + 1), lens_sub39, lens_sub37, lens_sub52), lens_grad4(lens_perm0(lens_add47 + 1), lens_sub48, lens_sub37, lens_sub52)), lens_lerp2(lens_fade40, lens_grad4(lens_perm0(lens_add49 + 1), lens_sub39, lens_sub50, lens_sub52), lens_grad4(lens_perm0(lens_add51 + 1), lens_sub48, lens_sub50, lens_sub52)));
    return 0.96 * lens_lerp2(lens_fade1(lens_sub36), lens_lerp2(lens_fade38, lens_lerp2(lens_fade40, lens_grad4(lens_perm0(lens_add45), lens_sub39, lens_sub37, lens_sub36), lens_grad4(lens_perm0(lens_add47), lens_sub48, lens_sub37, lens_sub36)), lens_lerp2(lens_fade40, lens_grad4(lens_perm0(lens_add49), lens_sub39, lens_sub50, lens_sub36), lens_grad4(lens_perm0(lens_add51), lens_sub48, lens_sub50, lens_sub36))), lens_lerp53);
}

surface lens_surface(
    float ntime = 0)
{
    point lens_P = transform("shader", P);
    point lens_vadd55 = lens_P + lens_P * (sqrt(xcomp(lens_P) * xcomp(lens_P) + ycomp(lens_P) * ycomp(lens_P) + zcomp(lens_P) * zcomp(lens_P)) < 0.5 ? 2 : 1) * ntime;
    point lens_vadd56 = lens_vadd55 * 1.2 + point(0, 0, 0.37);
    point lens_vscale57 = lens_vadd56 * 2;
    point lens_vscale58 = lens_vadd56 * 4;
    float lens_add59 = abs(lens_snoise5(xcomp(lens_vadd56), ycomp(lens_vadd56), zcomp(lens_vadd56), 0)) + 0.5 * abs(lens_snoise5(xcomp(lens_vscale57), ycomp(lens_vscale57), zcomp(lens_vscale57), 1)) + 0.25 * abs(lens_snoise5(xcomp(lens_vscale58), ycomp(lens_vscale58), zcomp(lens_vscale58), 2));
    point lens_vscale60 = lens_vadd56 * 8;
    float lens_add61 = 0.5 + 0.5 * sin(min(max(5 * (xcomp(lens_vadd55) * xcomp(point(1, 0.3, 0)) + ycomp(lens_vadd55) * ycomp(point(1, 0.3, 0)) + zcomp(lens_vadd55) * zcomp(point(1, 0.3, 0)) + 0.5 * (lens_add59 + 0.125 * abs(lens_snoise5(xcomp(lens_vscale60), ycomp(lens_vscale60), zcomp(lens_vscale60), 3)))), (-1e+15)), 1e+15));
    float lens_mul62 = 3 * min(max(lens_add61, 0), 1);
    float lens_min63 = min(floor(lens_mul62), 2);
    point lens_vsellt64 = lens_min63 < 2 ? point(0.05, 0.05, 0.12) : point(0.3, 0.35, 0.6);
    point lens_vsellt65 = lens_min63 < 1 ? point(0.05, 0.05, 0.12) : lens_vsellt64;
    point lens_vscale66 = lens_vsellt65 * (-0.5);
    point lens_vsellt67 = lens_min63 < 2 ? point(0.3, 0.35, 0.6) : point(0.85, 0.85, 0.8);
    point lens_vsellt68 = lens_min63 < 1 ? point(0.05, 0.05, 0.12) : lens_vsellt67;
    point lens_vsellt69 = lens_min63 < 2 ? point(0.85, 0.85, 0.8) : point(0.95, 0.75, 0.4);
    point lens_vsellt70 = lens_min63 < 1 ? point(0.3, 0.35, 0.6) : lens_vsellt69;
    point lens_vsellt71 = lens_min63 < 1 ? point(0.85, 0.85, 0.8) : point(0.95, 0.75, 0.4);
    float lens_sub72 = lens_mul62 - lens_min63;
    point lens_vscale73 = ((lens_vscale66 + lens_vsellt68 * 1.5 + lens_vsellt70 * (-1.5) + lens_vsellt71 * 0.5) * lens_sub72 + (lens_vsellt65 + lens_vsellt68 * (-2.5) + lens_vsellt70 * 2 + lens_vsellt71 * (-0.5))) * lens_sub72;
    point lens_rgb = (lens_vscale73 + (lens_vscale66 + lens_vsellt70 * 0.5)) * lens_sub72 + lens_vsellt68;
    color lens_color = color(xcomp(lens_rgb), ycomp(lens_rgb), zcomp(lens_rgb));
    Oi = Os;
    Ci = Os * lens_color;
}
