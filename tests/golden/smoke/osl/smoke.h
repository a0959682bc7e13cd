/* texanim OSL include smoke (exact mode: the reference noise): generated, do not edit.
 * #include it in a shader, then call
 *   float smoke_value(point P, float ntime, ...)  the texture value
 *   color smoke_color(point P, float ntime, ...)  its linear colour
 * with ntime the normalised time in [0,1] and P in the texture's space
 * (e.g. transform("object", P)); the exposed parameters follow ntime. Every
 * name starts with smoke_. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
float smoke_perm0(float smoke_v8)
{
    float smoke_imod9 = smoke_v8 - 289.0 * floor((smoke_v8 + 0.5) / 289.0);
    float smoke_mul10 = (34.0 * smoke_imod9 + 10.0) * smoke_imod9;
    return smoke_mul10 - 289.0 * floor((smoke_mul10 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
float smoke_fade1(float smoke_t12)
{
    return smoke_t12 * smoke_t12 * smoke_t12 * (smoke_t12 * (smoke_t12 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
float smoke_lerp2(float smoke_t14, float smoke_a15, float smoke_b16)
{
    return smoke_a15 + smoke_t14 * (smoke_b16 - smoke_a15);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
float smoke_cell3(float smoke_v18, float smoke_sm19)
{
    float smoke_add20 = floor(smoke_v18) + smoke_sm19;
    float smoke_sub21 = smoke_add20 - 289.0 * floor(smoke_add20 * 0.0034602076124567475);
    float smoke_sellt22 = smoke_sub21 < 0.0 ? smoke_sub21 + 289.0 : smoke_sub21;
    return smoke_sellt22 < 288.5 ? smoke_sellt22 : smoke_sellt22 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
float smoke_grad4(float smoke_h24, float smoke_x25, float smoke_y26, float smoke_z27)
{
    float smoke_imod28 = smoke_h24 - 16.0 * floor((smoke_h24 + 0.5) / 16.0);
    float smoke_imod29 = smoke_imod28 - 2.0 * floor((smoke_imod28 + 0.5) / 2.0);
    float smoke_sellt30 = smoke_imod28 < 7.5 ? smoke_x25 : smoke_y26;
    float smoke_floor31 = floor(smoke_imod28 * 0.5);
    float smoke_sellt32 = smoke_imod28 < 3.5 ? smoke_y26 : (smoke_imod28 < 11.5 ? smoke_z27 : (smoke_imod29 < 0.5 ? smoke_x25 : smoke_z27));
    return (smoke_imod29 < 0.5 ? smoke_sellt30 : -smoke_sellt30) + (smoke_floor31 - 2.0 * floor((smoke_floor31 + 0.5) / 2.0) < 0.5 ? smoke_sellt32 : -smoke_sellt32);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
float smoke_snoise5(float smoke_x34, float smoke_y35, float smoke_z36, float smoke_sm37)
{
    float smoke_sub38 = smoke_z36 - floor(smoke_z36);
    float smoke_sub39 = smoke_y35 - floor(smoke_y35);
    float smoke_fade40 = smoke_fade1(smoke_sub39);
    float smoke_sub41 = smoke_x34 - floor(smoke_x34);
    float smoke_fade42 = smoke_fade1(smoke_sub41);
    float smoke_cell43 = smoke_cell3(smoke_x34, smoke_sm37);
    float smoke_cell44 = smoke_cell3(smoke_y35, smoke_sm37);
    float smoke_add45 = smoke_perm0(smoke_cell43) + smoke_cell44;
    float smoke_cell46 = smoke_cell3(smoke_z36, smoke_sm37);
    float smoke_add47 = smoke_perm0(smoke_add45) + smoke_cell46;
    float smoke_add48 = smoke_perm0(smoke_cell43 + 1.0) + smoke_cell44;
    float smoke_add49 = smoke_perm0(smoke_add48) + smoke_cell46;
    float smoke_sub50 = smoke_sub41 - 1.0;
    float smoke_add51 = smoke_perm0(smoke_add45 + 1.0) + smoke_cell46;
    float smoke_sub52 = smoke_sub39 - 1.0;
    float smoke_add53 = smoke_perm0(smoke_add48 + 1.0) + smoke_cell46;
    float smoke_sub54 = smoke_sub38 - 1.0;
    float smoke_lerp55 = smoke_lerp2(smoke_fade40, smoke_lerp2(smoke_fade42, smoke_grad4(smoke_perm0(smoke_add47 + 1.0), smoke_sub41, smoke_sub39, smoke_sub54), smoke_grad4(smoke_perm0(smoke_add49 + 1.0), smoke_sub50, smoke_sub39, smoke_sub54)), smoke_lerp2(smoke_fade42, smoke_grad4(smoke_perm0(smoke_add51 + 1.0), smoke_sub41, smoke_sub52, smoke_sub54), smoke_grad4(smoke_perm0(smoke_add53 + 1.0), smoke_sub50, smoke_sub52, smoke_sub54)));
    return 0.96 * smoke_lerp2(smoke_fade1(smoke_sub38), smoke_lerp2(smoke_fade40, smoke_lerp2(smoke_fade42, smoke_grad4(smoke_perm0(smoke_add47), smoke_sub41, smoke_sub39, smoke_sub38), smoke_grad4(smoke_perm0(smoke_add49), smoke_sub50, smoke_sub39, smoke_sub38)), smoke_lerp2(smoke_fade42, smoke_grad4(smoke_perm0(smoke_add51), smoke_sub41, smoke_sub52, smoke_sub38), smoke_grad4(smoke_perm0(smoke_add53), smoke_sub50, smoke_sub52, smoke_sub38))), smoke_lerp55);
}

/* sin(x): x less k pi/2 in three parts (k the nearest integer to x 2/pi), then the sine or cosine polynomial by k mod 4 */
float smoke_sin6(float smoke_x57)
{
    float smoke_floor58 = floor(smoke_x57 * 0.6366197466850281 + 0.5);
    float smoke_sub59 = smoke_floor58 - 4.0 * floor(smoke_floor58 * 0.25);
    float smoke_sub60 = smoke_x57 - smoke_floor58 * 1.5703125 - smoke_floor58 * 0.0004837512969970703 - smoke_floor58 * 7.549790126404332e-08;
    float smoke_mul61 = smoke_sub60 * smoke_sub60;
    float smoke_add62 = smoke_sub60 + smoke_sub60 * smoke_mul61 * (smoke_mul61 * (smoke_mul61 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    float smoke_add63 = 1.0 - smoke_mul61 * 0.5 + smoke_mul61 * smoke_mul61 * (smoke_mul61 * (smoke_mul61 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return smoke_sub59 < 0.5 ? smoke_add62 : (smoke_sub59 < 1.5 ? smoke_add63 : (smoke_sub59 < 2.5 ? -smoke_add62 : -smoke_add63));
}

/* cos(x) as sin(x) one quadrant on */
float smoke_cos7(float smoke_x65)
{
    float smoke_floor66 = floor(smoke_x65 * 0.6366197466850281 + 0.5);
    float smoke_add67 = smoke_floor66 + 1.0;
    float smoke_sub68 = smoke_add67 - 4.0 * floor(smoke_add67 * 0.25);
    float smoke_sub69 = smoke_x65 - smoke_floor66 * 1.5703125 - smoke_floor66 * 0.0004837512969970703 - smoke_floor66 * 7.549790126404332e-08;
    float smoke_mul70 = smoke_sub69 * smoke_sub69;
    float smoke_add71 = smoke_sub69 + smoke_sub69 * smoke_mul70 * (smoke_mul70 * (smoke_mul70 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    float smoke_add72 = 1.0 - smoke_mul70 * 0.5 + smoke_mul70 * smoke_mul70 * (smoke_mul70 * (smoke_mul70 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return smoke_sub68 < 0.5 ? smoke_add71 : (smoke_sub68 < 1.5 ? smoke_add72 : (smoke_sub68 < 2.5 ? -smoke_add71 : -smoke_add72));
}

float smoke_value(
    point smoke_P,
    float ntime)
{
    float smoke_mul77 = 6.283185307179586 * ntime;
    point smoke_vadd78 = smoke_P + ((point(1.0, 0.0, 0.0) * smoke_cos7(smoke_mul77) + point(0.0, 0.0, 1.0) * smoke_sin6(smoke_mul77) - point(1.0, 0.0, 0.0)) * 0.15 + point(0.0, (-1.0), 0.0) * (1.2 * ntime));
    point smoke_vscale79 = smoke_vadd78 * 2.0;
    point smoke_vscale80 = smoke_vscale79 * 2.0;
    point smoke_vscale81 = smoke_vscale79 * 4.0;
    float smoke_add82 = abs(smoke_snoise5(smoke_vscale79[0], smoke_vscale79[1], smoke_vscale79[2], 0.0)) + 0.5 * abs(smoke_snoise5(smoke_vscale80[0], smoke_vscale80[1], smoke_vscale80[2], 1.0)) + 0.25 * abs(smoke_snoise5(smoke_vscale81[0], smoke_vscale81[1], smoke_vscale81[2], 2.0));
    point smoke_vadd83 = (smoke_vadd78 + point(smoke_add82, smoke_add82, smoke_add82) * 0.12) * 2.5 + point(0.1, 0.2, 0.37);
    point smoke_vscale84 = smoke_vadd83 * 2.0;
    point smoke_vscale85 = smoke_vadd83 * 4.0;
    float smoke_add86 = abs(smoke_snoise5(smoke_vadd83[0], smoke_vadd83[1], smoke_vadd83[2], 0.0)) + 0.5 * abs(smoke_snoise5(smoke_vscale84[0], smoke_vscale84[1], smoke_vscale84[2], 1.0)) + 0.25 * abs(smoke_snoise5(smoke_vscale85[0], smoke_vscale85[1], smoke_vscale85[2], 2.0));
    point smoke_vscale87 = smoke_vadd83 * 8.0;
    point smoke_vscale88 = smoke_vadd83 * 16.0;
    float smoke_mul89 = 0.9 * (smoke_add86 + 0.125 * abs(smoke_snoise5(smoke_vscale87[0], smoke_vscale87[1], smoke_vscale87[2], 3.0)) + 0.0625 * abs(smoke_snoise5(smoke_vscale88[0], smoke_vscale88[1], smoke_vscale88[2], 4.0)));
    float smoke_v74 = smoothstep(0.15, 1.1, smoke_mul89);
    return smoke_v74;
}

color smoke_color(
    point smoke_P,
    float ntime)
{
    float smoke_mul91 = 6.283185307179586 * ntime;
    point smoke_vadd92 = smoke_P + ((point(1.0, 0.0, 0.0) * smoke_cos7(smoke_mul91) + point(0.0, 0.0, 1.0) * smoke_sin6(smoke_mul91) - point(1.0, 0.0, 0.0)) * 0.15 + point(0.0, (-1.0), 0.0) * (1.2 * ntime));
    point smoke_vscale93 = smoke_vadd92 * 2.0;
    point smoke_vscale94 = smoke_vscale93 * 2.0;
    point smoke_vscale95 = smoke_vscale93 * 4.0;
    float smoke_add96 = abs(smoke_snoise5(smoke_vscale93[0], smoke_vscale93[1], smoke_vscale93[2], 0.0)) + 0.5 * abs(smoke_snoise5(smoke_vscale94[0], smoke_vscale94[1], smoke_vscale94[2], 1.0)) + 0.25 * abs(smoke_snoise5(smoke_vscale95[0], smoke_vscale95[1], smoke_vscale95[2], 2.0));
    point smoke_vadd97 = (smoke_vadd92 + point(smoke_add96, smoke_add96, smoke_add96) * 0.12) * 2.5 + point(0.1, 0.2, 0.37);
    point smoke_vscale98 = smoke_vadd97 * 2.0;
    point smoke_vscale99 = smoke_vadd97 * 4.0;
    float smoke_add100 = abs(smoke_snoise5(smoke_vadd97[0], smoke_vadd97[1], smoke_vadd97[2], 0.0)) + 0.5 * abs(smoke_snoise5(smoke_vscale98[0], smoke_vscale98[1], smoke_vscale98[2], 1.0)) + 0.25 * abs(smoke_snoise5(smoke_vscale99[0], smoke_vscale99[1], smoke_vscale99[2], 2.0));
    point smoke_vscale101 = smoke_vadd97 * 8.0;
    point smoke_vscale102 = smoke_vadd97 * 16.0;
    float smoke_mul103 = 0.9 * (smoke_add100 + 0.125 * abs(smoke_snoise5(smoke_vscale101[0], smoke_vscale101[1], smoke_vscale101[2], 3.0)) + 0.0625 * abs(smoke_snoise5(smoke_vscale102[0], smoke_vscale102[1], smoke_vscale102[2], 4.0)));
    float smoke_mul104 = 3.0 * min(max(smoothstep(0.15, 1.1, smoke_mul103), 0.0), 1.0);
    float smoke_min105 = min(floor(smoke_mul104), 2.0);
    point smoke_vsellt106 = smoke_min105 < 1.0 ? point(0.02, 0.02, 0.03) : (smoke_min105 < 2.0 ? point(0.02, 0.02, 0.03) : point(0.25, 0.25, 0.28));
    point smoke_vscale107 = smoke_vsellt106 * (-0.5);
    point smoke_vsellt108 = smoke_min105 < 1.0 ? point(0.02, 0.02, 0.03) : (smoke_min105 < 2.0 ? point(0.25, 0.25, 0.28) : point(0.6, 0.6, 0.62));
    point smoke_vsellt109 = smoke_min105 < 1.0 ? point(0.25, 0.25, 0.28) : (smoke_min105 < 2.0 ? point(0.6, 0.6, 0.62) : point(0.92, 0.92, 0.95));
    point smoke_vsellt110 = smoke_min105 < 1.0 ? point(0.6, 0.6, 0.62) : point(0.92, 0.92, 0.95);
    float smoke_sub111 = smoke_mul104 - smoke_min105;
    point smoke_vscale112 = ((smoke_vscale107 + smoke_vsellt108 * 1.5 + smoke_vsellt109 * (-1.5) + smoke_vsellt110 * 0.5) * smoke_sub111 + (smoke_vsellt106 + smoke_vsellt108 * (-2.5) + smoke_vsellt109 * 2.0 + smoke_vsellt110 * (-0.5))) * smoke_sub111;
    point smoke_rgb75 = (smoke_vscale112 + (smoke_vscale107 + smoke_vsellt109 * 0.5)) * smoke_sub111 + smoke_vsellt108;
    color smoke_c76 = color(smoke_rgb75[0], smoke_rgb75[1], smoke_rgb75[2]);
    return smoke_c76;
}

