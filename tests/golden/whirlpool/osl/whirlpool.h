/* texanim OSL include ta (exact mode: the reference noise): generated, do not edit.
 * #include it in a shader, then call
 *   float ta_value(point P, float ntime, ...)  the texture value
 *   color ta_color(point P, float ntime, ...)  its linear colour
 * with ntime the normalised time in [0,1] and P in the texture's space
 * (e.g. transform("object", P)); the exposed parameters follow ntime. Every
 * name starts with ta_. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
float ta_perm0(float ta_v9)
{
    float ta_imod10 = ta_v9 - 289.0 * floor((ta_v9 + 0.5) / 289.0);
    float ta_mul11 = (34.0 * ta_imod10 + 10.0) * ta_imod10;
    return ta_mul11 - 289.0 * floor((ta_mul11 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
float ta_fade1(float ta_t13)
{
    return ta_t13 * ta_t13 * ta_t13 * (ta_t13 * (ta_t13 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
float ta_lerp2(float ta_t15, float ta_a16, float ta_b17)
{
    return ta_a16 + ta_t15 * (ta_b17 - ta_a16);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
float ta_cell3(float ta_v19, float ta_sm20)
{
    float ta_add21 = floor(ta_v19) + ta_sm20;
    float ta_sub22 = ta_add21 - 289.0 * floor(ta_add21 * 0.0034602076124567475);
    float ta_sellt23 = ta_sub22 < 0.0 ? ta_sub22 + 289.0 : ta_sub22;
    return ta_sellt23 < 288.5 ? ta_sellt23 : ta_sellt23 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
float ta_grad4(float ta_h25, float ta_x26, float ta_y27, float ta_z28)
{
    float ta_imod29 = ta_h25 - 16.0 * floor((ta_h25 + 0.5) / 16.0);
    float ta_imod30 = ta_imod29 - 2.0 * floor((ta_imod29 + 0.5) / 2.0);
    float ta_sellt31 = ta_imod29 < 7.5 ? ta_x26 : ta_y27;
    float ta_floor32 = floor(ta_imod29 * 0.5);
    float ta_sellt33 = ta_imod29 < 3.5 ? ta_y27 : (ta_imod29 < 11.5 ? ta_z28 : (ta_imod30 < 0.5 ? ta_x26 : ta_z28));
    return (ta_imod30 < 0.5 ? ta_sellt31 : -ta_sellt31) + (ta_floor32 - 2.0 * floor((ta_floor32 + 0.5) / 2.0) < 0.5 ? ta_sellt33 : -ta_sellt33);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
float ta_snoise5(float ta_x35, float ta_y36, float ta_z37, float ta_sm38)
{
    float ta_sub39 = ta_z37 - floor(ta_z37);
    float ta_sub40 = ta_y36 - floor(ta_y36);
    float ta_fade41 = ta_fade1(ta_sub40);
    float ta_sub42 = ta_x35 - floor(ta_x35);
    float ta_fade43 = ta_fade1(ta_sub42);
    float ta_cell44 = ta_cell3(ta_x35, ta_sm38);
    float ta_cell45 = ta_cell3(ta_y36, ta_sm38);
    float ta_add46 = ta_perm0(ta_cell44) + ta_cell45;
    float ta_cell47 = ta_cell3(ta_z37, ta_sm38);
    float ta_add48 = ta_perm0(ta_add46) + ta_cell47;
    float ta_add49 = ta_perm0(ta_cell44 + 1.0) + ta_cell45;
    float ta_add50 = ta_perm0(ta_add49) + ta_cell47;
    float ta_sub51 = ta_sub42 - 1.0;
    float ta_add52 = ta_perm0(ta_add46 + 1.0) + ta_cell47;
    float ta_sub53 = ta_sub40 - 1.0;
    float ta_add54 = ta_perm0(ta_add49 + 1.0) + ta_cell47;
    float ta_sub55 = ta_sub39 - 1.0;
    float ta_lerp56 = ta_lerp2(ta_fade41, ta_lerp2(ta_fade43, ta_grad4(ta_perm0(ta_add48 + 1.0), ta_sub42, ta_sub40, ta_sub55), ta_grad4(ta_perm0(ta_add50 + 1.0), ta_sub51, ta_sub40, ta_sub55)), ta_lerp2(ta_fade43, ta_grad4(ta_perm0(ta_add52 + 1.0), ta_sub42, ta_sub53, ta_sub55), ta_grad4(ta_perm0(ta_add54 + 1.0), ta_sub51, ta_sub53, ta_sub55)));
    return 0.96 * ta_lerp2(ta_fade1(ta_sub39), ta_lerp2(ta_fade41, ta_lerp2(ta_fade43, ta_grad4(ta_perm0(ta_add48), ta_sub42, ta_sub40, ta_sub39), ta_grad4(ta_perm0(ta_add50), ta_sub51, ta_sub40, ta_sub39)), ta_lerp2(ta_fade43, ta_grad4(ta_perm0(ta_add52), ta_sub42, ta_sub53, ta_sub39), ta_grad4(ta_perm0(ta_add54), ta_sub51, ta_sub53, ta_sub39))), ta_lerp56);
}

/* sin(x): x less k pi/2 in three parts (k the nearest integer to x 2/pi), then the sine or cosine polynomial by k mod 4 */
float ta_sin6(float ta_x58)
{
    float ta_floor59 = floor(ta_x58 * 0.6366197466850281 + 0.5);
    float ta_sub60 = ta_floor59 - 4.0 * floor(ta_floor59 * 0.25);
    float ta_sub61 = ta_x58 - ta_floor59 * 1.5703125 - ta_floor59 * 0.0004837512969970703 - ta_floor59 * 7.549790126404332e-08;
    float ta_mul62 = ta_sub61 * ta_sub61;
    float ta_add63 = ta_sub61 + ta_sub61 * ta_mul62 * (ta_mul62 * (ta_mul62 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    float ta_add64 = 1.0 - ta_mul62 * 0.5 + ta_mul62 * ta_mul62 * (ta_mul62 * (ta_mul62 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return ta_sub60 < 0.5 ? ta_add63 : (ta_sub60 < 1.5 ? ta_add64 : (ta_sub60 < 2.5 ? -ta_add63 : -ta_add64));
}

/* cos(x) as sin(x) one quadrant on */
float ta_cos7(float ta_x66)
{
    float ta_floor67 = floor(ta_x66 * 0.6366197466850281 + 0.5);
    float ta_add68 = ta_floor67 + 1.0;
    float ta_sub69 = ta_add68 - 4.0 * floor(ta_add68 * 0.25);
    float ta_sub70 = ta_x66 - ta_floor67 * 1.5703125 - ta_floor67 * 0.0004837512969970703 - ta_floor67 * 7.549790126404332e-08;
    float ta_mul71 = ta_sub70 * ta_sub70;
    float ta_add72 = ta_sub70 + ta_sub70 * ta_mul71 * (ta_mul71 * (ta_mul71 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    float ta_add73 = 1.0 - ta_mul71 * 0.5 + ta_mul71 * ta_mul71 * (ta_mul71 * (ta_mul71 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return ta_sub69 < 0.5 ? ta_add72 : (ta_sub69 < 1.5 ? ta_add73 : (ta_sub69 < 2.5 ? -ta_add72 : -ta_add73));
}

/* exp(x): k the nearest integer to x / ln 2, the polynomial of x - k ln 2 (ln 2 in two parts) times 2^k built from the bits of k */
float ta_exp8(float ta_x75)
{
    float ta_min76 = min(max(ta_x75, (-87.0)), 88.0);
    float ta_floor77 = floor(ta_min76 * 1.4426950216293335 + 0.5);
    float ta_sub78 = ta_min76 - ta_floor77 * 0.693359375 - ta_floor77 * (-0.00021219444170128554);
    float ta_abs79 = abs(ta_floor77);
    float ta_floor80 = floor(ta_abs79);
    float ta_mul81 = (ta_sub78 * ta_sub78 * (((((0.00019875691214110702 * ta_sub78 + 0.001398199936375022) * ta_sub78 + 0.008333452045917511) * ta_sub78 + 0.04166579619050026) * ta_sub78 + 0.1666666567325592) * ta_sub78 + 0.5) + ta_sub78 + 1.0) * (ta_floor80 - 2.0 * floor(ta_floor80 * 0.5) < 0.5 ? 1.0 : (ta_floor77 < 0.0 ? 0.5 : 2.0));
    float ta_floor82 = floor(ta_abs79 * 0.5);
    float ta_floor83 = floor(ta_abs79 * 0.25);
    float ta_floor84 = floor(ta_abs79 * 0.125);
    float ta_mul85 = ta_mul81 * (ta_floor82 - 2.0 * floor(ta_floor82 * 0.5) < 0.5 ? 1.0 : (ta_floor77 < 0.0 ? 0.25 : 4.0)) * (ta_floor83 - 2.0 * floor(ta_floor83 * 0.5) < 0.5 ? 1.0 : (ta_floor77 < 0.0 ? 0.0625 : 16.0)) * (ta_floor84 - 2.0 * floor(ta_floor84 * 0.5) < 0.5 ? 1.0 : (ta_floor77 < 0.0 ? 0.00390625 : 256.0));
    float ta_floor86 = floor(ta_abs79 * 0.0625);
    float ta_floor87 = floor(ta_abs79 * 0.03125);
    float ta_floor88 = floor(ta_abs79 * 0.015625);
    return ta_mul85 * (ta_floor86 - 2.0 * floor(ta_floor86 * 0.5) < 0.5 ? 1.0 : (ta_floor77 < 0.0 ? 1.52587890625e-05 : 65536.0)) * (ta_floor87 - 2.0 * floor(ta_floor87 * 0.5) < 0.5 ? 1.0 : (ta_floor77 < 0.0 ? 2.3283064365386963e-10 : 4294967296.0)) * (ta_floor88 - 2.0 * floor(ta_floor88 * 0.5) < 0.5 ? 1.0 : (ta_floor77 < 0.0 ? 5.421010862427522e-20 : 1.8446744073709552e+19));
}

float ta_value(
    point ta_P,
    float ntime)
{
    float ta_dot93 = ta_P[0] * 1.0 + ta_P[1] * 0.0 + ta_P[2] * 0.0;
    float ta_dot94 = ta_P[0] * 0.0 + ta_P[1] * 1.0 + ta_P[2] * 0.0;
    float ta_div95 = 1.0 / (1.0 + (ta_dot93 * ta_dot93 + ta_dot94 * ta_dot94) / 0.2025);
    float ta_exp96 = ta_exp8(0.3 * ntime * ta_div95);
    float ta_mul97 = 9.42477796076938 * ntime * ta_div95;
    float ta_cos98 = ta_cos7(ta_mul97);
    float ta_sin99 = ta_sin6(ta_mul97);
    point ta_vadd100 = ta_P + (point(1.0, 0.0, 0.0) * (ta_exp96 * (ta_dot93 * ta_cos98 + ta_dot94 * ta_sin99) - ta_dot93) + point(0.0, 1.0, 0.0) * (ta_exp96 * (ta_dot94 * ta_cos98 - ta_dot93 * ta_sin99) - ta_dot94));
    point ta_vadd101 = ta_vadd100 * 2.0 + point(0.0, 0.0, 0.37);
    point ta_vscale102 = ta_vadd101 * 2.0;
    point ta_vscale103 = ta_vadd101 * 4.0;
    float ta_add104 = abs(ta_snoise5(ta_vadd101[0], ta_vadd101[1], ta_vadd101[2], 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale102[0], ta_vscale102[1], ta_vscale102[2], 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale103[0], ta_vscale103[1], ta_vscale103[2], 2.0));
    point ta_vscale105 = ta_vadd101 * 8.0;
    float ta_v90 = 0.5 + 0.5 * ta_sin6(min(max(6.0 * (ta_vadd100[0] * 1.0 + ta_vadd100[1] * 0.0 + ta_vadd100[2] * 0.0 + 0.8 * (ta_add104 + 0.125 * abs(ta_snoise5(ta_vscale105[0], ta_vscale105[1], ta_vscale105[2], 3.0)))), (-1e+15)), 1e+15));
    return ta_v90;
}

color ta_color(
    point ta_P,
    float ntime)
{
    float ta_dot107 = ta_P[0] * 1.0 + ta_P[1] * 0.0 + ta_P[2] * 0.0;
    float ta_dot108 = ta_P[0] * 0.0 + ta_P[1] * 1.0 + ta_P[2] * 0.0;
    float ta_div109 = 1.0 / (1.0 + (ta_dot107 * ta_dot107 + ta_dot108 * ta_dot108) / 0.2025);
    float ta_exp110 = ta_exp8(0.3 * ntime * ta_div109);
    float ta_mul111 = 9.42477796076938 * ntime * ta_div109;
    float ta_cos112 = ta_cos7(ta_mul111);
    float ta_sin113 = ta_sin6(ta_mul111);
    point ta_vadd114 = ta_P + (point(1.0, 0.0, 0.0) * (ta_exp110 * (ta_dot107 * ta_cos112 + ta_dot108 * ta_sin113) - ta_dot107) + point(0.0, 1.0, 0.0) * (ta_exp110 * (ta_dot108 * ta_cos112 - ta_dot107 * ta_sin113) - ta_dot108));
    point ta_vadd115 = ta_vadd114 * 2.0 + point(0.0, 0.0, 0.37);
    point ta_vscale116 = ta_vadd115 * 2.0;
    point ta_vscale117 = ta_vadd115 * 4.0;
    float ta_add118 = abs(ta_snoise5(ta_vadd115[0], ta_vadd115[1], ta_vadd115[2], 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale116[0], ta_vscale116[1], ta_vscale116[2], 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale117[0], ta_vscale117[1], ta_vscale117[2], 2.0));
    point ta_vscale119 = ta_vadd115 * 8.0;
    float ta_add120 = 0.5 + 0.5 * ta_sin6(min(max(6.0 * (ta_vadd114[0] * 1.0 + ta_vadd114[1] * 0.0 + ta_vadd114[2] * 0.0 + 0.8 * (ta_add118 + 0.125 * abs(ta_snoise5(ta_vscale119[0], ta_vscale119[1], ta_vscale119[2], 3.0)))), (-1e+15)), 1e+15));
    float ta_mul121 = 4.0 * min(max(ta_add120, 0.0), 1.0);
    float ta_min122 = min(floor(ta_mul121), 3.0);
    point ta_vsellt123 = ta_min122 < 2.0 ? point(0.0, 0.05, 0.15) : (ta_min122 < 3.0 ? point(0.0, 0.2, 0.4) : point(0.1, 0.45, 0.6));
    point ta_vscale124 = ta_vsellt123 * (-0.5);
    point ta_vsellt125 = ta_min122 < 2.0 ? (ta_min122 < 1.0 ? point(0.0, 0.05, 0.15) : point(0.0, 0.2, 0.4)) : (ta_min122 < 3.0 ? point(0.1, 0.45, 0.6) : point(0.6, 0.85, 0.9));
    point ta_vsellt126 = ta_min122 < 2.0 ? (ta_min122 < 1.0 ? point(0.0, 0.2, 0.4) : point(0.1, 0.45, 0.6)) : (ta_min122 < 3.0 ? point(0.6, 0.85, 0.9) : point(0.95, 1.0, 1.0));
    point ta_vsellt127 = ta_min122 < 2.0 ? (ta_min122 < 1.0 ? point(0.1, 0.45, 0.6) : point(0.6, 0.85, 0.9)) : point(0.95, 1.0, 1.0);
    float ta_sub128 = ta_mul121 - ta_min122;
    point ta_vscale129 = ((ta_vscale124 + ta_vsellt125 * 1.5 + ta_vsellt126 * (-1.5) + ta_vsellt127 * 0.5) * ta_sub128 + (ta_vsellt123 + ta_vsellt125 * (-2.5) + ta_vsellt126 * 2.0 + ta_vsellt127 * (-0.5))) * ta_sub128;
    point ta_rgb91 = (ta_vscale129 + (ta_vscale124 + ta_vsellt126 * 0.5)) * ta_sub128 + ta_vsellt125;
    color ta_c92 = color(ta_rgb91[0], ta_rgb91[1], ta_rgb91[2]);
    return ta_c92;
}

