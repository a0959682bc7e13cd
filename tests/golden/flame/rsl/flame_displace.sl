/* texanim displacement shader (exact mode: the reference noise): generated, do not edit.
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

displacement ta_displace(
    float ntime = 0;
    float Km = 0.1)
{
    point ta_P = transform("shader", P);
    float ta_div55 = xcomp(ta_P) / 0.55;
    uniform float ta_mul56 = 18.84955592153876 * ntime;
    uniform point ta_vadd57 = point(1, 0, 0) * (0.05 * (1 - 0.2 * cos(ta_mul56))) + point(0, 0, 1) * (0.05 * (0 - 0.2 * sin(ta_mul56))) + point(0, (-1), 0) * -(1.5 * ntime);
    point ta_vsub58 = ta_P - ta_vadd57;
    point ta_vscale59 = ta_vsub58 * 4;
    float ta_snoise60 = ta_snoise5(xcomp(ta_vscale59), ycomp(ta_vscale59), zcomp(ta_vscale59), 0);
    point ta_vscale61 = (ta_vsub58 + point(ta_snoise60, ta_snoise60, ta_snoise60) * 0.05) * 3;
    point ta_vmul62 = point(xcomp(ta_vscale61) * xcomp(point(1, 0.5, 1)), ycomp(ta_vscale61) * ycomp(point(1, 0.5, 1)), zcomp(ta_vscale61) * zcomp(point(1, 0.5, 1)));
    point ta_vscale63 = ta_vmul62 * 2;
    point ta_vscale64 = ta_vmul62 * 4;
    float ta_add65 = abs(ta_snoise5(xcomp(ta_vmul62), ycomp(ta_vmul62), zcomp(ta_vmul62), 0)) + 0.5 * abs(ta_snoise5(xcomp(ta_vscale63), ycomp(ta_vscale63), zcomp(ta_vscale63), 1)) + 0.25 * abs(ta_snoise5(xcomp(ta_vscale64), ycomp(ta_vscale64), zcomp(ta_vscale64), 2));
    point ta_vscale66 = ta_vmul62 * 8;
    point ta_vscale67 = ta_vmul62 * 16;
    float ta_mul68 = 0.9 * (ta_add65 + 0.125 * abs(ta_snoise5(xcomp(ta_vscale66), ycomp(ta_vscale66), zcomp(ta_vscale66), 3)) + 0.0625 * abs(ta_snoise5(xcomp(ta_vscale67), ycomp(ta_vscale67), zcomp(ta_vscale67), 4)));
    float ta_value = min(max(1 - (ycomp(ta_P) - (-1)) / 1.9 - ta_div55 * ta_div55 - ta_mul68, 0), 1);
    P = P + Km * (ta_value - 0.5) * normalize(N);
    N = calculatenormal(P);
}
