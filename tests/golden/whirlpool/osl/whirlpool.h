/* texanim OSL include whirlpool (exact mode: the reference noise): generated, do not edit.
 * #include it in a shader, then call
 *   float whirlpool_value(point P, float ntime, ...)  the texture value
 *   color whirlpool_color(point P, float ntime, ...)  its linear colour
 * with ntime the normalised time in [0,1] and P in the texture's space
 * (e.g. transform("object", P)); the exposed parameters follow ntime. Every
 * name starts with whirlpool_. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
float whirlpool_perm0(float whirlpool_v9)
{
    float whirlpool_imod10 = whirlpool_v9 - 289.0 * floor((whirlpool_v9 + 0.5) / 289.0);
    float whirlpool_mul11 = (34.0 * whirlpool_imod10 + 10.0) * whirlpool_imod10;
    return whirlpool_mul11 - 289.0 * floor((whirlpool_mul11 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
float whirlpool_fade1(float whirlpool_t13)
{
    return whirlpool_t13 * whirlpool_t13 * whirlpool_t13 * (whirlpool_t13 * (whirlpool_t13 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
float whirlpool_lerp2(float whirlpool_t15, float whirlpool_a16, float whirlpool_b17)
{
    return whirlpool_a16 + whirlpool_t15 * (whirlpool_b17 - whirlpool_a16);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
float whirlpool_cell3(float whirlpool_v19, float whirlpool_sm20)
{
    float whirlpool_add21 = floor(whirlpool_v19) + whirlpool_sm20;
    float whirlpool_sub22 = whirlpool_add21 - 289.0 * floor(whirlpool_add21 * 0.0034602076124567475);
    float whirlpool_sellt23 = whirlpool_sub22 < 0.0 ? whirlpool_sub22 + 289.0 : whirlpool_sub22;
    return whirlpool_sellt23 < 288.5 ? whirlpool_sellt23 : whirlpool_sellt23 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
float whirlpool_grad4(float whirlpool_h25, float whirlpool_x26, float whirlpool_y27, float whirlpool_z28)
{
    float whirlpool_imod29 = whirlpool_h25 - 16.0 * floor((whirlpool_h25 + 0.5) / 16.0);
    float whirlpool_imod30 = whirlpool_imod29 - 2.0 * floor((whirlpool_imod29 + 0.5) / 2.0);
    float whirlpool_sellt31 = whirlpool_imod29 < 7.5 ? whirlpool_x26 : whirlpool_y27;
    float whirlpool_floor32 = floor(whirlpool_imod29 * 0.5);
    float whirlpool_sellt33 = whirlpool_imod29 < 3.5 ? whirlpool_y27 : (whirlpool_imod29 < 11.5 ? whirlpool_z28 : (whirlpool_imod30 < 0.5 ? whirlpool_x26 : whirlpool_z28));
    return (whirlpool_imod30 < 0.5 ? whirlpool_sellt31 : -whirlpool_sellt31) + (whirlpool_floor32 - 2.0 * floor((whirlpool_floor32 + 0.5) / 2.0) < 0.5 ? whirlpool_sellt33 : -whirlpool_sellt33);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
float whirlpool_snoise5(float whirlpool_x35, float whirlpool_y36, float whirlpool_z37, float whirlpool_sm38)
{
    float whirlpool_sub39 = whirlpool_z37 - floor(whirlpool_z37);
    float whirlpool_sub40 = whirlpool_y36 - floor(whirlpool_y36);
    float whirlpool_fade41 = whirlpool_fade1(whirlpool_sub40);
    float whirlpool_sub42 = whirlpool_x35 - floor(whirlpool_x35);
    float whirlpool_fade43 = whirlpool_fade1(whirlpool_sub42);
    float whirlpool_cell44 = whirlpool_cell3(whirlpool_x35, whirlpool_sm38);
    float whirlpool_cell45 = whirlpool_cell3(whirlpool_y36, whirlpool_sm38);
    float whirlpool_add46 = whirlpool_perm0(whirlpool_cell44) + whirlpool_cell45;
    float whirlpool_cell47 = whirlpool_cell3(whirlpool_z37, whirlpool_sm38);
    float whirlpool_add48 = whirlpool_perm0(whirlpool_add46) + whirlpool_cell47;
    float whirlpool_add49 = whirlpool_perm0(whirlpool_cell44 + 1.0) + whirlpool_cell45;
    float whirlpool_add50 = whirlpool_perm0(whirlpool_add49) + whirlpool_cell47;
    float whirlpool_sub51 = whirlpool_sub42 - 1.0;
    float whirlpool_add52 = whirlpool_perm0(whirlpool_add46 + 1.0) + whirlpool_cell47;
    float whirlpool_sub53 = whirlpool_sub40 - 1.0;
    float whirlpool_add54 = whirlpool_perm0(whirlpool_add49 + 1.0) + whirlpool_cell47;
    float whirlpool_sub55 = whirlpool_sub39 - 1.0;
    float whirlpool_lerp56 = whirlpool_lerp2(whirlpool_fade41, whirlpool_lerp2(whirlpool_fade43, whirlpool_grad4(whirlpool_perm0(whirlpool_add48 + 1.0), whirlpool_sub42, whirlpool_sub40, whirlpool_sub55), whirlpool_grad4(whirlpool_perm0(whirlpool_add50 + 1.0), whirlpool_sub51, whirlpool_sub40, whirlpool_sub55)), whirlpool_lerp2(whirlpool_fade43, whirlpool_grad4(whirlpool_perm0(whirlpool_add52 + 1.0), whirlpool_sub42, whirlpool_sub53, whirlpool_sub55), whirlpool_grad4(whirlpool_perm0(whirlpool_add54 + 1.0), whirlpool_sub51, whirlpool_sub53, whirlpool_sub55)));
    return 0.96 * whirlpool_lerp2(whirlpool_fade1(whirlpool_sub39), whirlpool_lerp2(whirlpool_fade41, whirlpool_lerp2(whirlpool_fade43, whirlpool_grad4(whirlpool_perm0(whirlpool_add48), whirlpool_sub42, whirlpool_sub40, whirlpool_sub39), whirlpool_grad4(whirlpool_perm0(whirlpool_add50), whirlpool_sub51, whirlpool_sub40, whirlpool_sub39)), whirlpool_lerp2(whirlpool_fade43, whirlpool_grad4(whirlpool_perm0(whirlpool_add52), whirlpool_sub42, whirlpool_sub53, whirlpool_sub39), whirlpool_grad4(whirlpool_perm0(whirlpool_add54), whirlpool_sub51, whirlpool_sub53, whirlpool_sub39))), whirlpool_lerp56);
}

/* sin(x): x less k pi/2 in three parts (k the nearest integer to x 2/pi), then the sine or cosine polynomial by k mod 4 */
float whirlpool_sin6(float whirlpool_x58)
{
    float whirlpool_floor59 = floor(whirlpool_x58 * 0.6366197466850281 + 0.5);
    float whirlpool_sub60 = whirlpool_floor59 - 4.0 * floor(whirlpool_floor59 * 0.25);
    float whirlpool_sub61 = whirlpool_x58 - whirlpool_floor59 * 1.5703125 - whirlpool_floor59 * 0.0004837512969970703 - whirlpool_floor59 * 7.549790126404332e-08;
    float whirlpool_mul62 = whirlpool_sub61 * whirlpool_sub61;
    float whirlpool_add63 = whirlpool_sub61 + whirlpool_sub61 * whirlpool_mul62 * (whirlpool_mul62 * (whirlpool_mul62 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    float whirlpool_add64 = 1.0 - whirlpool_mul62 * 0.5 + whirlpool_mul62 * whirlpool_mul62 * (whirlpool_mul62 * (whirlpool_mul62 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return whirlpool_sub60 < 0.5 ? whirlpool_add63 : (whirlpool_sub60 < 1.5 ? whirlpool_add64 : (whirlpool_sub60 < 2.5 ? -whirlpool_add63 : -whirlpool_add64));
}

/* cos(x) as sin(x) one quadrant on */
float whirlpool_cos7(float whirlpool_x66)
{
    float whirlpool_floor67 = floor(whirlpool_x66 * 0.6366197466850281 + 0.5);
    float whirlpool_add68 = whirlpool_floor67 + 1.0;
    float whirlpool_sub69 = whirlpool_add68 - 4.0 * floor(whirlpool_add68 * 0.25);
    float whirlpool_sub70 = whirlpool_x66 - whirlpool_floor67 * 1.5703125 - whirlpool_floor67 * 0.0004837512969970703 - whirlpool_floor67 * 7.549790126404332e-08;
    float whirlpool_mul71 = whirlpool_sub70 * whirlpool_sub70;
    float whirlpool_add72 = whirlpool_sub70 + whirlpool_sub70 * whirlpool_mul71 * (whirlpool_mul71 * (whirlpool_mul71 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    float whirlpool_add73 = 1.0 - whirlpool_mul71 * 0.5 + whirlpool_mul71 * whirlpool_mul71 * (whirlpool_mul71 * (whirlpool_mul71 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return whirlpool_sub69 < 0.5 ? whirlpool_add72 : (whirlpool_sub69 < 1.5 ? whirlpool_add73 : (whirlpool_sub69 < 2.5 ? -whirlpool_add72 : -whirlpool_add73));
}

/* exp(x): k the nearest integer to x / ln 2, the polynomial of x - k ln 2 (ln 2 in two parts) times 2^k built from the bits of k */
float whirlpool_exp8(float whirlpool_x75)
{
    float whirlpool_min76 = min(max(whirlpool_x75, (-87.0)), 88.0);
    float whirlpool_floor77 = floor(whirlpool_min76 * 1.4426950216293335 + 0.5);
    float whirlpool_sub78 = whirlpool_min76 - whirlpool_floor77 * 0.693359375 - whirlpool_floor77 * (-0.00021219444170128554);
    float whirlpool_abs79 = abs(whirlpool_floor77);
    float whirlpool_floor80 = floor(whirlpool_abs79);
    float whirlpool_mul81 = (whirlpool_sub78 * whirlpool_sub78 * (((((0.00019875691214110702 * whirlpool_sub78 + 0.001398199936375022) * whirlpool_sub78 + 0.008333452045917511) * whirlpool_sub78 + 0.04166579619050026) * whirlpool_sub78 + 0.1666666567325592) * whirlpool_sub78 + 0.5) + whirlpool_sub78 + 1.0) * (whirlpool_floor80 - 2.0 * floor(whirlpool_floor80 * 0.5) < 0.5 ? 1.0 : (whirlpool_floor77 < 0.0 ? 0.5 : 2.0));
    float whirlpool_floor82 = floor(whirlpool_abs79 * 0.5);
    float whirlpool_floor83 = floor(whirlpool_abs79 * 0.25);
    float whirlpool_floor84 = floor(whirlpool_abs79 * 0.125);
    float whirlpool_mul85 = whirlpool_mul81 * (whirlpool_floor82 - 2.0 * floor(whirlpool_floor82 * 0.5) < 0.5 ? 1.0 : (whirlpool_floor77 < 0.0 ? 0.25 : 4.0)) * (whirlpool_floor83 - 2.0 * floor(whirlpool_floor83 * 0.5) < 0.5 ? 1.0 : (whirlpool_floor77 < 0.0 ? 0.0625 : 16.0)) * (whirlpool_floor84 - 2.0 * floor(whirlpool_floor84 * 0.5) < 0.5 ? 1.0 : (whirlpool_floor77 < 0.0 ? 0.00390625 : 256.0));
    float whirlpool_floor86 = floor(whirlpool_abs79 * 0.0625);
    float whirlpool_floor87 = floor(whirlpool_abs79 * 0.03125);
    float whirlpool_floor88 = floor(whirlpool_abs79 * 0.015625);
    return whirlpool_mul85 * (whirlpool_floor86 - 2.0 * floor(whirlpool_floor86 * 0.5) < 0.5 ? 1.0 : (whirlpool_floor77 < 0.0 ? 1.52587890625e-05 : 65536.0)) * (whirlpool_floor87 - 2.0 * floor(whirlpool_floor87 * 0.5) < 0.5 ? 1.0 : (whirlpool_floor77 < 0.0 ? 2.3283064365386963e-10 : 4294967296.0)) * (whirlpool_floor88 - 2.0 * floor(whirlpool_floor88 * 0.5) < 0.5 ? 1.0 : (whirlpool_floor77 < 0.0 ? 5.421010862427522e-20 : 1.8446744073709552e+19));
}

float whirlpool_value(
    point whirlpool_P,
    float ntime)
{
    float whirlpool_dot93 = whirlpool_P[0] * 1.0 + whirlpool_P[1] * 0.0 + whirlpool_P[2] * 0.0;
    float whirlpool_dot94 = whirlpool_P[0] * 0.0 + whirlpool_P[1] * 1.0 + whirlpool_P[2] * 0.0;
    float whirlpool_div95 = 1.0 / (1.0 + (whirlpool_dot93 * whirlpool_dot93 + whirlpool_dot94 * whirlpool_dot94) / 0.2025);
    float whirlpool_exp96 = whirlpool_exp8(0.3 * ntime * whirlpool_div95);
    float whirlpool_mul97 = 9.42477796076938 * ntime * whirlpool_div95;
    float whirlpool_cos98 = whirlpool_cos7(whirlpool_mul97);
    float whirlpool_sin99 = whirlpool_sin6(whirlpool_mul97);
    point whirlpool_vadd100 = whirlpool_P + (point(1.0, 0.0, 0.0) * (whirlpool_exp96 * (whirlpool_dot93 * whirlpool_cos98 + whirlpool_dot94 * whirlpool_sin99) - whirlpool_dot93) + point(0.0, 1.0, 0.0) * (whirlpool_exp96 * (whirlpool_dot94 * whirlpool_cos98 - whirlpool_dot93 * whirlpool_sin99) - whirlpool_dot94));
    point whirlpool_vadd101 = whirlpool_vadd100 * 2.0 + point(0.0, 0.0, 0.37);
    point whirlpool_vscale102 = whirlpool_vadd101 * 2.0;
    point whirlpool_vscale103 = whirlpool_vadd101 * 4.0;
    float whirlpool_add104 = abs(whirlpool_snoise5(whirlpool_vadd101[0], whirlpool_vadd101[1], whirlpool_vadd101[2], 0.0)) + 0.5 * abs(whirlpool_snoise5(whirlpool_vscale102[0], whirlpool_vscale102[1], whirlpool_vscale102[2], 1.0)) + 0.25 * abs(whirlpool_snoise5(whirlpool_vscale103[0], whirlpool_vscale103[1], whirlpool_vscale103[2], 2.0));
    point whirlpool_vscale105 = whirlpool_vadd101 * 8.0;
    float whirlpool_v90 = 0.5 + 0.5 * whirlpool_sin6(min(max(6.0 * (whirlpool_vadd100[0] * 1.0 + whirlpool_vadd100[1] * 0.0 + whirlpool_vadd100[2] * 0.0 + 0.8 * (whirlpool_add104 + 0.125 * abs(whirlpool_snoise5(whirlpool_vscale105[0], whirlpool_vscale105[1], whirlpool_vscale105[2], 3.0)))), (-1e+15)), 1e+15));
    return whirlpool_v90;
}

color whirlpool_color(
    point whirlpool_P,
    float ntime)
{
    float whirlpool_dot107 = whirlpool_P[0] * 1.0 + whirlpool_P[1] * 0.0 + whirlpool_P[2] * 0.0;
    float whirlpool_dot108 = whirlpool_P[0] * 0.0 + whirlpool_P[1] * 1.0 + whirlpool_P[2] * 0.0;
    float whirlpool_div109 = 1.0 / (1.0 + (whirlpool_dot107 * whirlpool_dot107 + whirlpool_dot108 * whirlpool_dot108) / 0.2025);
    float whirlpool_exp110 = whirlpool_exp8(0.3 * ntime * whirlpool_div109);
    float whirlpool_mul111 = 9.42477796076938 * ntime * whirlpool_div109;
    float whirlpool_cos112 = whirlpool_cos7(whirlpool_mul111);
    float whirlpool_sin113 = whirlpool_sin6(whirlpool_mul111);
    point whirlpool_vadd114 = whirlpool_P + (point(1.0, 0.0, 0.0) * (whirlpool_exp110 * (whirlpool_dot107 * whirlpool_cos112 + whirlpool_dot108 * whirlpool_sin113) - whirlpool_dot107) + point(0.0, 1.0, 0.0) * (whirlpool_exp110 * (whirlpool_dot108 * whirlpool_cos112 - whirlpool_dot107 * whirlpool_sin113) - whirlpool_dot108));
    point whirlpool_vadd115 = whirlpool_vadd114 * 2.0 + point(0.0, 0.0, 0.37);
    point whirlpool_vscale116 = whirlpool_vadd115 * 2.0;
    point whirlpool_vscale117 = whirlpool_vadd115 * 4.0;
    float whirlpool_add118 = abs(whirlpool_snoise5(whirlpool_vadd115[0], whirlpool_vadd115[1], whirlpool_vadd115[2], 0.0)) + 0.5 * abs(whirlpool_snoise5(whirlpool_vscale116[0], whirlpool_vscale116[1], whirlpool_vscale116[2], 1.0)) + 0.25 * abs(whirlpool_snoise5(whirlpool_vscale117[0], whirlpool_vscale117[1], whirlpool_vscale117[2], 2.0));
    point whirlpool_vscale119 = whirlpool_vadd115 * 8.0;
    float whirlpool_add120 = 0.5 + 0.5 * whirlpool_sin6(min(max(6.0 * (whirlpool_vadd114[0] * 1.0 + whirlpool_vadd114[1] * 0.0 + whirlpool_vadd114[2] * 0.0 + 0.8 * (whirlpool_add118 + 0.125 * abs(whirlpool_snoise5(whirlpool_vscale119[0], whirlpool_vscale119[1], whirlpool_vscale119[2], 3.0)))), (-1e+15)), 1e+15));
    float whirlpool_mul121 = 4.0 * min(max(whirlpool_add120, 0.0), 1.0);
    float whirlpool_min122 = min(floor(whirlpool_mul121), 3.0);
    point whirlpool_vsellt123 = whirlpool_min122 < 2.0 ? point(0.0, 0.05, 0.15) : (whirlpool_min122 < 3.0 ? point(0.0, 0.2, 0.4) : point(0.1, 0.45, 0.6));
    point whirlpool_vscale124 = whirlpool_vsellt123 * (-0.5);
    point whirlpool_vsellt125 = whirlpool_min122 < 2.0 ? (whirlpool_min122 < 1.0 ? point(0.0, 0.05, 0.15) : point(0.0, 0.2, 0.4)) : (whirlpool_min122 < 3.0 ? point(0.1, 0.45, 0.6) : point(0.6, 0.85, 0.9));
    point whirlpool_vsellt126 = whirlpool_min122 < 2.0 ? (whirlpool_min122 < 1.0 ? point(0.0, 0.2, 0.4) : point(0.1, 0.45, 0.6)) : (whirlpool_min122 < 3.0 ? point(0.6, 0.85, 0.9) : point(0.95, 1.0, 1.0));
    point whirlpool_vsellt127 = whirlpool_min122 < 2.0 ? (whirlpool_min122 < 1.0 ? point(0.1, 0.45, 0.6) : point(0.6, 0.85, 0.9)) : point(0.95, 1.0, 1.0);
    float whirlpool_sub128 = whirlpool_mul121 - whirlpool_min122;
    point whirlpool_vscale129 = ((whirlpool_vscale124 + whirlpool_vsellt125 * 1.5 + whirlpool_vsellt126 * (-1.5) + whirlpool_vsellt127 * 0.5) * whirlpool_sub128 + (whirlpool_vsellt123 + whirlpool_vsellt125 * (-2.5) + whirlpool_vsellt126 * 2.0 + whirlpool_vsellt127 * (-0.5))) * whirlpool_sub128;
    point whirlpool_rgb91 = (whirlpool_vscale129 + (whirlpool_vscale124 + whirlpool_vsellt126 * 0.5)) * whirlpool_sub128 + whirlpool_vsellt125;
    color whirlpool_c92 = color(whirlpool_rgb91[0], whirlpool_rgb91[1], whirlpool_rgb91[2]);
    return whirlpool_c92;
}

