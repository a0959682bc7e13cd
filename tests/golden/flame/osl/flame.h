/* texanim OSL include flame (exact mode: the reference noise): generated, do not edit.
 * #include it in a shader, then call
 *   float flame_value(point P, float ntime, ...)  the texture value
 *   color flame_color(point P, float ntime, ...)  its linear colour
 * with ntime the normalised time in [0,1] and P in the texture's space
 * (e.g. transform("object", P)); the exposed parameters follow ntime. Every
 * name starts with flame_. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
float flame_perm0(float flame_v8)
{
    float flame_imod9 = flame_v8 - 289.0 * floor((flame_v8 + 0.5) / 289.0);
    float flame_mul10 = (34.0 * flame_imod9 + 10.0) * flame_imod9;
    return flame_mul10 - 289.0 * floor((flame_mul10 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
float flame_fade1(float flame_t12)
{
    return flame_t12 * flame_t12 * flame_t12 * (flame_t12 * (flame_t12 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
float flame_lerp2(float flame_t14, float flame_a15, float flame_b16)
{
    return flame_a15 + flame_t14 * (flame_b16 - flame_a15);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
float flame_cell3(float flame_v18, float flame_sm19)
{
    float flame_add20 = floor(flame_v18) + flame_sm19;
    float flame_sub21 = flame_add20 - 289.0 * floor(flame_add20 * 0.0034602076124567475);
    float flame_sellt22 = flame_sub21 < 0.0 ? flame_sub21 + 289.0 : flame_sub21;
    return flame_sellt22 < 288.5 ? flame_sellt22 : flame_sellt22 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
float flame_grad4(float flame_h24, float flame_x25, float flame_y26, float flame_z27)
{
    float flame_imod28 = flame_h24 - 16.0 * floor((flame_h24 + 0.5) / 16.0);
    float flame_imod29 = flame_imod28 - 2.0 * floor((flame_imod28 + 0.5) / 2.0);
    float flame_sellt30 = flame_imod28 < 7.5 ? flame_x25 : flame_y26;
    float flame_floor31 = floor(flame_imod28 * 0.5);
    float flame_sellt32 = flame_imod28 < 3.5 ? flame_y26 : (flame_imod28 < 11.5 ? flame_z27 : (flame_imod29 < 0.5 ? flame_x25 : flame_z27));
    return (flame_imod29 < 0.5 ? flame_sellt30 : -flame_sellt30) + (flame_floor31 - 2.0 * floor((flame_floor31 + 0.5) / 2.0) < 0.5 ? flame_sellt32 : -flame_sellt32);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
float flame_snoise5(float flame_x34, float flame_y35, float flame_z36, float flame_sm37)
{
    float flame_sub38 = flame_z36 - floor(flame_z36);
    float flame_sub39 = flame_y35 - floor(flame_y35);
    float flame_fade40 = flame_fade1(flame_sub39);
    float flame_sub41 = flame_x34 - floor(flame_x34);
    float flame_fade42 = flame_fade1(flame_sub41);
    float flame_cell43 = flame_cell3(flame_x34, flame_sm37);
    float flame_cell44 = flame_cell3(flame_y35, flame_sm37);
    float flame_add45 = flame_perm0(flame_cell43) + flame_cell44;
    float flame_cell46 = flame_cell3(flame_z36, flame_sm37);
    float flame_add47 = flame_perm0(flame_add45) + flame_cell46;
    float flame_add48 = flame_perm0(flame_cell43 + 1.0) + flame_cell44;
    float flame_add49 = flame_perm0(flame_add48) + flame_cell46;
    float flame_sub50 = flame_sub41 - 1.0;
    float flame_add51 = flame_perm0(flame_add45 + 1.0) + flame_cell46;
    float flame_sub52 = flame_sub39 - 1.0;
    float flame_add53 = flame_perm0(flame_add48 + 1.0) + flame_cell46;
    float flame_sub54 = flame_sub38 - 1.0;
    float flame_lerp55 = flame_lerp2(flame_fade40, flame_lerp2(flame_fade42, flame_grad4(flame_perm0(flame_add47 + 1.0), flame_sub41, flame_sub39, flame_sub54), flame_grad4(flame_perm0(flame_add49 + 1.0), flame_sub50, flame_sub39, flame_sub54)), flame_lerp2(flame_fade42, flame_grad4(flame_perm0(flame_add51 + 1.0), flame_sub41, flame_sub52, flame_sub54), flame_grad4(flame_perm0(flame_add53 + 1.0), flame_sub50, flame_sub52, flame_sub54)));
    return 0.96 * flame_lerp2(flame_fade1(flame_sub38), flame_lerp2(flame_fade40, flame_lerp2(flame_fade42, flame_grad4(flame_perm0(flame_add47), flame_sub41, flame_sub39, flame_sub38), flame_grad4(flame_perm0(flame_add49), flame_sub50, flame_sub39, flame_sub38)), flame_lerp2(flame_fade42, flame_grad4(flame_perm0(flame_add51), flame_sub41, flame_sub52, flame_sub38), flame_grad4(flame_perm0(flame_add53), flame_sub50, flame_sub52, flame_sub38))), flame_lerp55);
}

/* sin(x): x less k pi/2 in three parts (k the nearest integer to x 2/pi), then the sine or cosine polynomial by k mod 4 */
float flame_sin6(float flame_x57)
{
    float flame_floor58 = floor(flame_x57 * 0.6366197466850281 + 0.5);
    float flame_sub59 = flame_floor58 - 4.0 * floor(flame_floor58 * 0.25);
    float flame_sub60 = flame_x57 - flame_floor58 * 1.5703125 - flame_floor58 * 0.0004837512969970703 - flame_floor58 * 7.549790126404332e-08;
    float flame_mul61 = flame_sub60 * flame_sub60;
    float flame_add62 = flame_sub60 + flame_sub60 * flame_mul61 * (flame_mul61 * (flame_mul61 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    float flame_add63 = 1.0 - flame_mul61 * 0.5 + flame_mul61 * flame_mul61 * (flame_mul61 * (flame_mul61 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return flame_sub59 < 0.5 ? flame_add62 : (flame_sub59 < 1.5 ? flame_add63 : (flame_sub59 < 2.5 ? -flame_add62 : -flame_add63));
}

/* cos(x) as sin(x) one quadrant on */
float flame_cos7(float flame_x65)
{
    float flame_floor66 = floor(flame_x65 * 0.6366197466850281 + 0.5);
    float flame_add67 = flame_floor66 + 1.0;
    float flame_sub68 = flame_add67 - 4.0 * floor(flame_add67 * 0.25);
    float flame_sub69 = flame_x65 - flame_floor66 * 1.5703125 - flame_floor66 * 0.0004837512969970703 - flame_floor66 * 7.549790126404332e-08;
    float flame_mul70 = flame_sub69 * flame_sub69;
    float flame_add71 = flame_sub69 + flame_sub69 * flame_mul70 * (flame_mul70 * (flame_mul70 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    float flame_add72 = 1.0 - flame_mul70 * 0.5 + flame_mul70 * flame_mul70 * (flame_mul70 * (flame_mul70 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return flame_sub68 < 0.5 ? flame_add71 : (flame_sub68 < 1.5 ? flame_add72 : (flame_sub68 < 2.5 ? -flame_add71 : -flame_add72));
}

float flame_value(
    point flame_P,
    float ntime)
{
    float flame_div77 = flame_P[0] / 0.55;
    float flame_mul78 = 18.84955592153876 * ntime;
    point flame_vadd79 = point(1.0, 0.0, 0.0) * (0.05 * (1.0 - 0.2 * flame_cos7(flame_mul78))) + point(0.0, 0.0, 1.0) * (0.05 * (0.0 - 0.2 * flame_sin6(flame_mul78))) + point(0.0, (-1.0), 0.0) * -(1.5 * ntime);
    point flame_vsub80 = flame_P - flame_vadd79;
    point flame_vscale81 = flame_vsub80 * 4.0;
    float flame_snoise82 = flame_snoise5(flame_vscale81[0], flame_vscale81[1], flame_vscale81[2], 0.0);
    point flame_vmul83 = (flame_vsub80 + point(flame_snoise82, flame_snoise82, flame_snoise82) * 0.05) * 3.0 * point(1.0, 0.5, 1.0);
    point flame_vscale84 = flame_vmul83 * 2.0;
    point flame_vscale85 = flame_vmul83 * 4.0;
    float flame_add86 = abs(flame_snoise5(flame_vmul83[0], flame_vmul83[1], flame_vmul83[2], 0.0)) + 0.5 * abs(flame_snoise5(flame_vscale84[0], flame_vscale84[1], flame_vscale84[2], 1.0)) + 0.25 * abs(flame_snoise5(flame_vscale85[0], flame_vscale85[1], flame_vscale85[2], 2.0));
    point flame_vscale87 = flame_vmul83 * 8.0;
    point flame_vscale88 = flame_vmul83 * 16.0;
    float flame_mul89 = 0.9 * (flame_add86 + 0.125 * abs(flame_snoise5(flame_vscale87[0], flame_vscale87[1], flame_vscale87[2], 3.0)) + 0.0625 * abs(flame_snoise5(flame_vscale88[0], flame_vscale88[1], flame_vscale88[2], 4.0)));
    float flame_v74 = min(max(1.0 - (flame_P[1] - (-1.0)) / 1.9 - flame_div77 * flame_div77 - flame_mul89, 0.0), 1.0);
    return flame_v74;
}

color flame_color(
    point flame_P,
    float ntime)
{
    float flame_div91 = flame_P[0] / 0.55;
    float flame_mul92 = 18.84955592153876 * ntime;
    point flame_vadd93 = point(1.0, 0.0, 0.0) * (0.05 * (1.0 - 0.2 * flame_cos7(flame_mul92))) + point(0.0, 0.0, 1.0) * (0.05 * (0.0 - 0.2 * flame_sin6(flame_mul92))) + point(0.0, (-1.0), 0.0) * -(1.5 * ntime);
    point flame_vsub94 = flame_P - flame_vadd93;
    point flame_vscale95 = flame_vsub94 * 4.0;
    float flame_snoise96 = flame_snoise5(flame_vscale95[0], flame_vscale95[1], flame_vscale95[2], 0.0);
    point flame_vmul97 = (flame_vsub94 + point(flame_snoise96, flame_snoise96, flame_snoise96) * 0.05) * 3.0 * point(1.0, 0.5, 1.0);
    point flame_vscale98 = flame_vmul97 * 2.0;
    point flame_vscale99 = flame_vmul97 * 4.0;
    float flame_add100 = abs(flame_snoise5(flame_vmul97[0], flame_vmul97[1], flame_vmul97[2], 0.0)) + 0.5 * abs(flame_snoise5(flame_vscale98[0], flame_vscale98[1], flame_vscale98[2], 1.0)) + 0.25 * abs(flame_snoise5(flame_vscale99[0], flame_vscale99[1], flame_vscale99[2], 2.0));
    point flame_vscale101 = flame_vmul97 * 8.0;
    point flame_vscale102 = flame_vmul97 * 16.0;
    float flame_mul103 = 0.9 * (flame_add100 + 0.125 * abs(flame_snoise5(flame_vscale101[0], flame_vscale101[1], flame_vscale101[2], 3.0)) + 0.0625 * abs(flame_snoise5(flame_vscale102[0], flame_vscale102[1], flame_vscale102[2], 4.0)));
    float flame_mul104 = 5.0 * min(max(min(max(1.0 - (flame_P[1] - (-1.0)) / 1.9 - flame_div91 * flame_div91 - flame_mul103, 0.0), 1.0), 0.0), 1.0);
    float flame_min105 = min(floor(flame_mul104), 4.0);
    point flame_vsellt106 = flame_min105 < 2.0 ? point(0.0, 0.0, 0.0) : (flame_min105 < 3.0 ? point(0.35, 0.02, 0.0) : (flame_min105 < 4.0 ? point(0.85, 0.18, 0.01) : point(1.0, 0.55, 0.08)));
    point flame_vscale107 = flame_vsellt106 * (-0.5);
    point flame_vsellt108 = flame_min105 < 2.0 ? (flame_min105 < 1.0 ? point(0.0, 0.0, 0.0) : point(0.35, 0.02, 0.0)) : (flame_min105 < 3.0 ? point(0.85, 0.18, 0.01) : (flame_min105 < 4.0 ? point(1.0, 0.55, 0.08) : point(1.0, 0.9, 0.45)));
    point flame_vsellt109 = flame_min105 < 2.0 ? (flame_min105 < 1.0 ? point(0.35, 0.02, 0.0) : point(0.85, 0.18, 0.01)) : (flame_min105 < 3.0 ? point(1.0, 0.55, 0.08) : (flame_min105 < 4.0 ? point(1.0, 0.9, 0.45) : point(1.0, 1.0, 0.9)));
    point flame_vsellt110 = flame_min105 < 2.0 ? (flame_min105 < 1.0 ? point(0.85, 0.18, 0.01) : point(1.0, 0.55, 0.08)) : (flame_min105 < 3.0 ? point(1.0, 0.9, 0.45) : point(1.0, 1.0, 0.9));
    float flame_sub111 = flame_mul104 - flame_min105;
    point flame_vscale112 = ((flame_vscale107 + flame_vsellt108 * 1.5 + flame_vsellt109 * (-1.5) + flame_vsellt110 * 0.5) * flame_sub111 + (flame_vsellt106 + flame_vsellt108 * (-2.5) + flame_vsellt109 * 2.0 + flame_vsellt110 * (-0.5))) * flame_sub111;
    point flame_rgb75 = (flame_vscale112 + (flame_vscale107 + flame_vsellt109 * 0.5)) * flame_sub111 + flame_vsellt108;
    color flame_c76 = color(flame_rgb75[0], flame_rgb75[1], flame_rgb75[2]);
    return flame_c76;
}

