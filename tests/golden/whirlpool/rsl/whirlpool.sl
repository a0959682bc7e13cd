/* texanim surface shader (exact mode: the reference noise): generated, do not edit.
 * ntime is the normalised time in [0,1]; IR vectors are points. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
float whirlpool_perm0(float whirlpool_v6)
{
    float whirlpool_imod7 = whirlpool_v6 - 289 * floor((whirlpool_v6 + 0.5) / 289);
    float whirlpool_mul8 = (34 * whirlpool_imod7 + 10) * whirlpool_imod7;
    return whirlpool_mul8 - 289 * floor((whirlpool_mul8 + 0.5) / 289);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
float whirlpool_fade1(float whirlpool_t10)
{
    return whirlpool_t10 * whirlpool_t10 * whirlpool_t10 * (whirlpool_t10 * (whirlpool_t10 * 6 - 15) + 10);
}

/* a + t (b - a) */
float whirlpool_lerp2(float whirlpool_t12; float whirlpool_a13; float whirlpool_b14)
{
    return whirlpool_a13 + whirlpool_t12 * (whirlpool_b14 - whirlpool_a13);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
float whirlpool_cell3(float whirlpool_v16; float whirlpool_sm17)
{
    float whirlpool_add18 = floor(whirlpool_v16) + whirlpool_sm17;
    float whirlpool_sub19 = whirlpool_add18 - 289 * floor(whirlpool_add18 * 0.0034602076124567475);
    float whirlpool_sellt20 = whirlpool_sub19 < 0 ? whirlpool_sub19 + 289 : whirlpool_sub19;
    return whirlpool_sellt20 < 288.5 ? whirlpool_sellt20 : whirlpool_sellt20 - 289;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
float whirlpool_grad4(float whirlpool_h22; float whirlpool_x23; float whirlpool_y24; float whirlpool_z25)
{
    float whirlpool_imod26 = whirlpool_h22 - 16 * floor((whirlpool_h22 + 0.5) / 16);
    float whirlpool_imod27 = whirlpool_imod26 - 2 * floor((whirlpool_imod26 + 0.5) / 2);
    float whirlpool_sellt28 = whirlpool_imod26 < 7.5 ? whirlpool_x23 : whirlpool_y24;
    float whirlpool_floor29 = floor(whirlpool_imod26 * 0.5);
    float whirlpool_sellt30 = whirlpool_imod26 < 3.5 ? whirlpool_y24 : (whirlpool_imod26 < 11.5 ? whirlpool_z25 : (whirlpool_imod27 < 0.5 ? whirlpool_x23 : whirlpool_z25));
    return (whirlpool_imod27 < 0.5 ? whirlpool_sellt28 : -whirlpool_sellt28) + (whirlpool_floor29 - 2 * floor((whirlpool_floor29 + 0.5) / 2) < 0.5 ? whirlpool_sellt30 : -whirlpool_sellt30);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
float whirlpool_snoise5(float whirlpool_x32; float whirlpool_y33; float whirlpool_z34; float whirlpool_sm35)
{
    float whirlpool_sub36 = whirlpool_z34 - floor(whirlpool_z34);
    float whirlpool_sub37 = whirlpool_y33 - floor(whirlpool_y33);
    float whirlpool_fade38 = whirlpool_fade1(whirlpool_sub37);
    float whirlpool_sub39 = whirlpool_x32 - floor(whirlpool_x32);
    float whirlpool_fade40 = whirlpool_fade1(whirlpool_sub39);
    float whirlpool_cell41 = whirlpool_cell3(whirlpool_x32, whirlpool_sm35);
    float whirlpool_cell42 = whirlpool_cell3(whirlpool_y33, whirlpool_sm35);
    float whirlpool_add43 = whirlpool_perm0(whirlpool_cell41) + whirlpool_cell42;
    float whirlpool_cell44 = whirlpool_cell3(whirlpool_z34, whirlpool_sm35);
    float whirlpool_add45 = whirlpool_perm0(whirlpool_add43) + whirlpool_cell44;
    float whirlpool_add46 = whirlpool_perm0(whirlpool_cell41 + 1) + whirlpool_cell42;
    float whirlpool_add47 = whirlpool_perm0(whirlpool_add46) + whirlpool_cell44;
    float whirlpool_sub48 = whirlpool_sub39 - 1;
    float whirlpool_add49 = whirlpool_perm0(whirlpool_add43 + 1) + whirlpool_cell44;
    float whirlpool_sub50 = whirlpool_sub37 - 1;
    float whirlpool_add51 = whirlpool_perm0(whirlpool_add46 + 1) + whirlpool_cell44;
    float whirlpool_sub52 = whirlpool_sub36 - 1;
    float whirlpool_lerp53 = whirlpool_lerp2(whirlpool_fade38, whirlpool_lerp2(whirlpool_fade40, whirlpool_grad4(whirlpool_perm0(whirlpool_add45 + 1), whirlpool_sub39, whirlpool_sub37, whirlpool_sub52), whirlpool_grad4(whirlpool_perm0(whirlpool_add47 + 1), whirlpool_sub48, whirlpool_sub37, whirlpool_sub52)), whirlpool_lerp2(whirlpool_fade40, whirlpool_grad4(whirlpool_perm0(whirlpool_add49 + 1), whirlpool_sub39, whirlpool_sub50, whirlpool_sub52), whirlpool_grad4(whirlpool_perm0(whirlpool_add51 + 1), whirlpool_sub48, whirlpool_sub50, whirlpool_sub52)));
    return 0.96 * whirlpool_lerp2(whirlpool_fade1(whirlpool_sub36), whirlpool_lerp2(whirlpool_fade38, whirlpool_lerp2(whirlpool_fade40, whirlpool_grad4(whirlpool_perm0(whirlpool_add45), whirlpool_sub39, whirlpool_sub37, whirlpool_sub36), whirlpool_grad4(whirlpool_perm0(whirlpool_add47), whirlpool_sub48, whirlpool_sub37, whirlpool_sub36)), whirlpool_lerp2(whirlpool_fade40, whirlpool_grad4(whirlpool_perm0(whirlpool_add49), whirlpool_sub39, whirlpool_sub50, whirlpool_sub36), whirlpool_grad4(whirlpool_perm0(whirlpool_add51), whirlpool_sub48, whirlpool_sub50, whirlpool_sub36))), whirlpool_lerp53);
}

surface whirlpool_surface(
    float ntime = 0)
{
    point whirlpool_P = transform("shader", P);
    float whirlpool_dot55 = xcomp(whirlpool_P) * xcomp(point(1, 0, 0)) + ycomp(whirlpool_P) * ycomp(point(1, 0, 0)) + zcomp(whirlpool_P) * zcomp(point(1, 0, 0));
    float whirlpool_dot56 = xcomp(whirlpool_P) * xcomp(point(0, 1, 0)) + ycomp(whirlpool_P) * ycomp(point(0, 1, 0)) + zcomp(whirlpool_P) * zcomp(point(0, 1, 0));
    float whirlpool_div57 = 1 / (1 + (whirlpool_dot55 * whirlpool_dot55 + whirlpool_dot56 * whirlpool_dot56) / 0.2025);
    float whirlpool_exp58 = exp(0.3 * ntime * whirlpool_div57);
    float whirlpool_mul59 = 9.42477796076938 * ntime * whirlpool_div57;
    float whirlpool_cos60 = cos(whirlpool_mul59);
    float whirlpool_sin61 = sin(whirlpool_mul59);
    point whirlpool_vadd62 = whirlpool_P + (point(1, 0, 0) * (whirlpool_exp58 * (whirlpool_dot55 * whirlpool_cos60 + whirlpool_dot56 * whirlpool_sin61) - whirlpool_dot55) + point(0, 1, 0) * (whirlpool_exp58 * (whirlpool_dot56 * whirlpool_cos60 - whirlpool_dot55 * whirlpool_sin61) - whirlpool_dot56));
    point whirlpool_vadd63 = whirlpool_vadd62 * 2 + point(0, 0, 0.37);
    point whirlpool_vscale64 = whirlpool_vadd63 * 2;
    point whirlpool_vscale65 = whirlpool_vadd63 * 4;
    float whirlpool_add66 = abs(whirlpool_snoise5(xcomp(whirlpool_vadd63), ycomp(whirlpool_vadd63), zcomp(whirlpool_vadd63), 0)) + 0.5 * abs(whirlpool_snoise5(xcomp(whirlpool_vscale64), ycomp(whirlpool_vscale64), zcomp(whirlpool_vscale64), 1)) + 0.25 * abs(whirlpool_snoise5(xcomp(whirlpool_vscale65), ycomp(whirlpool_vscale65), zcomp(whirlpool_vscale65), 2));
    point whirlpool_vscale67 = whirlpool_vadd63 * 8;
    float whirlpool_add68 = 0.5 + 0.5 * sin(min(max(6 * (xcomp(whirlpool_vadd62) * xcomp(point(1, 0, 0)) + ycomp(whirlpool_vadd62) * ycomp(point(1, 0, 0)) + zcomp(whirlpool_vadd62) * zcomp(point(1, 0, 0)) + 0.8 * (whirlpool_add66 + 0.125 * abs(whirlpool_snoise5(xcomp(whirlpool_vscale67), ycomp(whirlpool_vscale67), zcomp(whirlpool_vscale67), 3)))), (-1e+15)), 1e+15));
    float whirlpool_mul69 = 4 * min(max(whirlpool_add68, 0), 1);
    float whirlpool_min70 = min(floor(whirlpool_mul69), 3);
    point whirlpool_vsellt71 = whirlpool_min70 < 3 ? point(0, 0.2, 0.4) : point(0.1, 0.45, 0.6);
    point whirlpool_vsellt72 = whirlpool_min70 < 2 ? point(0, 0.05, 0.15) : whirlpool_vsellt71;
    point whirlpool_vscale73 = whirlpool_vsellt72 * (-0.5);
    point whirlpool_vsellt74 = whirlpool_min70 < 1 ? point(0, 0.05, 0.15) : point(0, 0.2, 0.4);
    point whirlpool_vsellt75 = whirlpool_min70 < 3 ? point(0.1, 0.45, 0.6) : point(0.6, 0.85, 0.9);
    point whirlpool_vsellt76 = whirlpool_min70 < 2 ? whirlpool_vsellt74 : whirlpool_vsellt75;
    point whirlpool_vsellt77 = whirlpool_min70 < 1 ? point(0, 0.2, 0.4) : point(0.1, 0.45, 0.6);
    point whirlpool_vsellt78 = whirlpool_min70 < 3 ? point(0.6, 0.85, 0.9) : point(0.95, 1, 1);
    point whirlpool_vsellt79 = whirlpool_min70 < 2 ? whirlpool_vsellt77 : whirlpool_vsellt78;
    point whirlpool_vsellt80 = whirlpool_min70 < 1 ? point(0.1, 0.45, 0.6) : point(0.6, 0.85, 0.9);
    point whirlpool_vsellt81 = whirlpool_min70 < 2 ? whirlpool_vsellt80 : point(0.95, 1, 1);
    float whirlpool_sub82 = whirlpool_mul69 - whirlpool_min70;
    point whirlpool_vscale83 = ((whirlpool_vscale73 + whirlpool_vsellt76 * 1.5 + whirlpool_vsellt79 * (-1.5) + whirlpool_vsellt81 * 0.5) * whirlpool_sub82 + (whirlpool_vsellt72 + whirlpool_vsellt76 * (-2.5) + whirlpool_vsellt79 * 2 + whirlpool_vsellt81 * (-0.5))) * whirlpool_sub82;
    point whirlpool_rgb = (whirlpool_vscale83 + (whirlpool_vscale73 + whirlpool_vsellt79 * 0.5)) * whirlpool_sub82 + whirlpool_vsellt76;
    color whirlpool_color = color(xcomp(whirlpool_rgb), ycomp(whirlpool_rgb), zcomp(whirlpool_rgb));
    Oi = Os;
    Ci = Os * whirlpool_color;
}
