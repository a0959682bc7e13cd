/* texanim displacement shader (exact mode: the reference noise): generated, do not edit.
 * ntime is the normalised time in [0,1]; IR vectors are points. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
float flame_perm0(float flame_v6)
{
    float flame_imod7 = flame_v6 - 289 * floor((flame_v6 + 0.5) / 289);
    float flame_mul8 = (34 * flame_imod7 + 10) * flame_imod7;
    return flame_mul8 - 289 * floor((flame_mul8 + 0.5) / 289);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
float flame_fade1(float flame_t10)
{
    return flame_t10 * flame_t10 * flame_t10 * (flame_t10 * (flame_t10 * 6 - 15) + 10);
}

/* a + t (b - a) */
float flame_lerp2(float flame_t12; float flame_a13; float flame_b14)
{
    return flame_a13 + flame_t12 * (flame_b14 - flame_a13);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
float flame_cell3(float flame_v16; float flame_sm17)
{
    float flame_add18 = floor(flame_v16) + flame_sm17;
    float flame_sub19 = flame_add18 - 289 * floor(flame_add18 * 0.0034602076124567475);
    float flame_sellt20 = flame_sub19 < 0 ? flame_sub19 + 289 : flame_sub19;
    return flame_sellt20 < 288.5 ? flame_sellt20 : flame_sellt20 - 289;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
float flame_grad4(float flame_h22; float flame_x23; float flame_y24; float flame_z25)
{
    float flame_imod26 = flame_h22 - 16 * floor((flame_h22 + 0.5) / 16);
    float flame_imod27 = flame_imod26 - 2 * floor((flame_imod26 + 0.5) / 2);
    float flame_sellt28 = flame_imod26 < 7.5 ? flame_x23 : flame_y24;
    float flame_floor29 = floor(flame_imod26 * 0.5);
    float flame_sellt30 = flame_imod26 < 3.5 ? flame_y24 : (flame_imod26 < 11.5 ? flame_z25 : (flame_imod27 < 0.5 ? flame_x23 : flame_z25));
    return (flame_imod27 < 0.5 ? flame_sellt28 : -flame_sellt28) + (flame_floor29 - 2 * floor((flame_floor29 + 0.5) / 2) < 0.5 ? flame_sellt30 : -flame_sellt30);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
float flame_snoise5(float flame_x32; float flame_y33; float flame_z34; float flame_sm35)
{
    float flame_sub36 = flame_z34 - floor(flame_z34);
    float flame_sub37 = flame_y33 - floor(flame_y33);
    float flame_fade38 = flame_fade1(flame_sub37);
    float flame_sub39 = flame_x32 - floor(flame_x32);
    float flame_fade40 = flame_fade1(flame_sub39);
    float flame_cell41 = flame_cell3(flame_x32, flame_sm35);
    float flame_cell42 = flame_cell3(flame_y33, flame_sm35);
    float flame_add43 = flame_perm0(flame_cell41) + flame_cell42;
    float flame_cell44 = flame_cell3(flame_z34, flame_sm35);
    float flame_add45 = flame_perm0(flame_add43) + flame_cell44;
    float flame_add46 = flame_perm0(flame_cell41 + 1) + flame_cell42;
    float flame_add47 = flame_perm0(flame_add46) + flame_cell44;
    float flame_sub48 = flame_sub39 - 1;
    float flame_add49 = flame_perm0(flame_add43 + 1) + flame_cell44;
    float flame_sub50 = flame_sub37 - 1;
    float flame_add51 = flame_perm0(flame_add46 + 1) + flame_cell44;
    float flame_sub52 = flame_sub36 - 1;
    float flame_lerp53 = flame_lerp2(flame_fade38, flame_lerp2(flame_fade40, flame_grad4(flame_perm0(flame_add45 + 1), flame_sub39, flame_sub37, flame_sub52), flame_grad4(flame_perm0(flame_add47 + 1), flame_sub48, flame_sub37, flame_sub52)), flame_lerp2(flame_fade40, flame_grad4(flame_perm0(flame_add49 + 1), flame_sub39, flame_sub50, flame_sub52), flame_grad4(flame_perm0(flame_add51 + 1), flame_sub48, flame_sub50, flame_sub52)));
    return 0.96 * flame_lerp2(flame_fade1(flame_sub36), flame_lerp2(flame_fade38, flame_lerp2(flame_fade40, flame_grad4(flame_perm0(flame_add45), flame_sub39, flame_sub37, flame_sub36), flame_grad4(flame_perm0(flame_add47), flame_sub48, flame_sub37, flame_sub36)), flame_lerp2(flame_fade40, flame_grad4(flame_perm0(flame_add49), flame_sub39, flame_sub50, flame_sub36), flame_grad4(flame_perm0(flame_add51), flame_sub48, flame_sub50, flame_sub36))), flame_lerp53);
}

displacement flame_displace(
    float ntime = 0;
    float Km = 0.1)
{
    point flame_P = transform("shader", P);
    float flame_div55 = xcomp(flame_P) / 0.55;
    uniform float flame_mul56 = 18.84955592153876 * ntime;
    uniform point flame_vadd57 = point(1, 0, 0) * (0.05 * (1 - 0.2 * cos(flame_mul56))) + point(0, 0, 1) * (0.05 * (0 - 0.2 * sin(flame_mul56))) + point(0, (-1), 0) * -(1.5 * ntime);
    point flame_vsub58 = flame_P - flame_vadd57;
    point flame_vscale59 = flame_vsub58 * 4;
    float flame_snoise60 = flame_snoise5(xcomp(flame_vscale59), ycomp(flame_vscale59), zcomp(flame_vscale59), 0);
    point flame_vscale61 = (flame_vsub58 + point(flame_snoise60, flame_snoise60, flame_snoise60) * 0.05) * 3;
    point flame_vmul62 = point(xcomp(flame_vscale61) * xcomp(point(1, 0.5, 1)), ycomp(flame_vscale61) * ycomp(point(1, 0.5, 1)), zcomp(flame_vscale61) * zcomp(point(1, 0.5, 1)));
    point flame_vscale63 = flame_vmul62 * 2;
    point flame_vscale64 = flame_vmul62 * 4;
    float flame_add65 = abs(flame_snoise5(xcomp(flame_vmul62), ycomp(flame_vmul62), zcomp(flame_vmul62), 0)) + 0.5 * abs(flame_snoise5(xcomp(flame_vscale63), ycomp(flame_vscale63), zcomp(flame_vscale63), 1)) + 0.25 * abs(flame_snoise5(xcomp(flame_vscale64), ycomp(flame_vscale64), zcomp(flame_vscale64), 2));
    point flame_vscale66 = flame_vmul62 * 8;
    point flame_vscale67 = flame_vmul62 * 16;
    float flame_mul68 = 0.9 * (flame_add65 + 0.125 * abs(flame_snoise5(xcomp(flame_vscale66), ycomp(flame_vscale66), zcomp(flame_vscale66), 3)) + 0.0625 * abs(flame_snoise5(xcomp(flame_vscale67), ycomp(flame_vscale67), zcomp(flame_vscale67), 4)));
    float flame_value = min(max(1 - (ycomp(flame_P) - (-1)) / 1.9 - flame_div55 * flame_div55 - flame_mul68, 0), 1);
    P = P + Km * (flame_value - 0.5) * normalize(N);
    N = calculatenormal(P);
}
