/* texanim GLSL snippet ripples_t (exact mode: the reference noise): generated, do not edit.
 * GLSL ES 3.00 or GLSL 3.30: paste at file scope, then call
 *   highp float ripples_t_value(highp vec3 P, highp float ntime)  the texture value
 *   highp vec3  ripples_t_color(highp vec3 P, highp float ntime)  its linear RGB colour
 * with ntime the normalised time in [0,1]. Every name starts with ripples_t_; the
 * exposed parameters are uniforms the host sets. Needs highp floats. */

#if defined(GL_ES) && !defined(GL_FRAGMENT_PRECISION_HIGH)
#error "texanim needs highp floats in fragment shaders"
#endif

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float ripples_t_perm0(highp float ripples_t_v11)
{
    highp float ripples_t_imod12 = ripples_t_v11 - 289.0 * floor((ripples_t_v11 + 0.5) / 289.0);
    highp float ripples_t_mul13 = (34.0 * ripples_t_imod12 + 10.0) * ripples_t_imod12;
    return ripples_t_mul13 - 289.0 * floor((ripples_t_mul13 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float ripples_t_fade1(highp float ripples_t_t15)
{
    return ripples_t_t15 * ripples_t_t15 * ripples_t_t15 * (ripples_t_t15 * (ripples_t_t15 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float ripples_t_lerp2(highp float ripples_t_t17, highp float ripples_t_a18, highp float ripples_t_b19)
{
    return ripples_t_a18 + ripples_t_t17 * (ripples_t_b19 - ripples_t_a18);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float ripples_t_cell3(highp float ripples_t_v21, highp float ripples_t_sm22)
{
    highp float ripples_t_add23 = floor(ripples_t_v21) + ripples_t_sm22;
    highp float ripples_t_sub24 = ripples_t_add23 - 289.0 * floor(ripples_t_add23 * 0.0034602076124567475);
    highp float ripples_t_sellt25 = ripples_t_sub24 < 0.0 ? ripples_t_sub24 + 289.0 : ripples_t_sub24;
    return ripples_t_sellt25 < 288.5 ? ripples_t_sellt25 : ripples_t_sellt25 - 289.0;
}

/* the w cell of v mod the period wp plus sw = seed mod wp */
highp float ripples_t_cellw4(highp float ripples_t_v27, highp float ripples_t_sw28, highp float ripples_t_wp29)
{
    highp float ripples_t_add30 = floor(ripples_t_v27) + ripples_t_sw28;
    highp float ripples_t_sub31 = ripples_t_add30 - ripples_t_wp29 * floor(ripples_t_add30 * (1.0 / ripples_t_wp29));
    highp float ripples_t_sellt32 = ripples_t_sub31 < 0.0 ? ripples_t_sub31 + ripples_t_wp29 : ripples_t_sub31;
    return ripples_t_sellt32 < ripples_t_wp29 - 0.5 ? ripples_t_sellt32 : ripples_t_sellt32 - ripples_t_wp29;
}

/* the 4-D gradient h mod 32 (zero on axis h mod 32 / 8, signs from bits 0, 1, 2) dotted with (x, y, z, w) */
highp float ripples_t_gradw5(highp float ripples_t_h34, highp float ripples_t_x35, highp float ripples_t_y36, highp float ripples_t_z37, highp float ripples_t_w38)
{
    highp float ripples_t_imod39 = ripples_t_h34 - 32.0 * floor((ripples_t_h34 + 0.5) / 32.0);
    highp float ripples_t_floor40 = floor(ripples_t_imod39 * 0.125);
    highp float ripples_t_sub41 = ripples_t_imod39 - 8.0 * ripples_t_floor40;
    highp float ripples_t_sellt42 = ripples_t_floor40 < 0.5 ? ripples_t_y36 : ripples_t_x35;
    highp float ripples_t_floor43 = floor(ripples_t_sub41 * 0.5);
    highp float ripples_t_sellt44 = ripples_t_floor40 < 1.5 ? ripples_t_z37 : ripples_t_y36;
    highp float ripples_t_sellt45 = ripples_t_floor40 < 2.5 ? ripples_t_w38 : ripples_t_z37;
    return (ripples_t_sub41 - 2.0 * floor((ripples_t_sub41 + 0.5) / 2.0) < 0.5 ? ripples_t_sellt42 : -ripples_t_sellt42) + (ripples_t_floor43 - 2.0 * floor((ripples_t_floor43 + 0.5) / 2.0) < 0.5 ? ripples_t_sellt44 : -ripples_t_sellt44) + (floor(ripples_t_sub41 * 0.25) < 0.5 ? ripples_t_sellt45 : -ripples_t_sellt45);
}

/* signed 4-D reference noise 0.64 n in [-1,1], periodic in w with the integer period wp; sm the seed mod 289, sw the seed mod wp */
highp float ripples_t_snoisew6(highp float ripples_t_x47, highp float ripples_t_y48, highp float ripples_t_z49, highp float ripples_t_w50, highp float ripples_t_sm51, highp float ripples_t_wp52, highp float ripples_t_sw53)
{
    highp float ripples_t_sub54 = ripples_t_w50 - floor(ripples_t_w50);
    highp float ripples_t_sub55 = ripples_t_z49 - floor(ripples_t_z49);
    highp float ripples_t_fade56 = ripples_t_fade1(ripples_t_sub55);
    highp float ripples_t_sub57 = ripples_t_y48 - floor(ripples_t_y48);
    highp float ripples_t_fade58 = ripples_t_fade1(ripples_t_sub57);
    highp float ripples_t_sub59 = ripples_t_x47 - floor(ripples_t_x47);
    highp float ripples_t_fade60 = ripples_t_fade1(ripples_t_sub59);
    highp float ripples_t_cell61 = ripples_t_cell3(ripples_t_x47, ripples_t_sm51);
    highp float ripples_t_cell62 = ripples_t_cell3(ripples_t_y48, ripples_t_sm51);
    highp float ripples_t_add63 = ripples_t_perm0(ripples_t_cell61) + ripples_t_cell62;
    highp float ripples_t_cell64 = ripples_t_cell3(ripples_t_z49, ripples_t_sm51);
    highp float ripples_t_add65 = ripples_t_perm0(ripples_t_add63) + ripples_t_cell64;
    highp float ripples_t_perm66 = ripples_t_perm0(ripples_t_add65);
    highp float ripples_t_cellw67 = ripples_t_cellw4(ripples_t_w50, ripples_t_sw53, ripples_t_wp52);
    highp float ripples_t_add68 = ripples_t_perm0(ripples_t_cell61 + 1.0) + ripples_t_cell62;
    highp float ripples_t_add69 = ripples_t_perm0(ripples_t_add68) + ripples_t_cell64;
    highp float ripples_t_perm70 = ripples_t_perm0(ripples_t_add69);
    highp float ripples_t_sub71 = ripples_t_sub59 - 1.0;
    highp float ripples_t_add72 = ripples_t_perm0(ripples_t_add63 + 1.0) + ripples_t_cell64;
    highp float ripples_t_perm73 = ripples_t_perm0(ripples_t_add72);
    highp float ripples_t_sub74 = ripples_t_sub57 - 1.0;
    highp float ripples_t_add75 = ripples_t_perm0(ripples_t_add68 + 1.0) + ripples_t_cell64;
    highp float ripples_t_perm76 = ripples_t_perm0(ripples_t_add75);
    highp float ripples_t_lerp77 = ripples_t_lerp2(ripples_t_fade58, ripples_t_lerp2(ripples_t_fade60, ripples_t_gradw5(ripples_t_perm0(ripples_t_perm66 + ripples_t_cellw67), ripples_t_sub59, ripples_t_sub57, ripples_t_sub55, ripples_t_sub54), ripples_t_gradw5(ripples_t_perm0(ripples_t_perm70 + ripples_t_cellw67), ripples_t_sub71, ripples_t_sub57, ripples_t_sub55, ripples_t_sub54)), ripples_t_lerp2(ripples_t_fade60, ripples_t_gradw5(ripples_t_perm0(ripples_t_perm73 + ripples_t_cellw67), ripples_t_sub59, ripples_t_sub74, ripples_t_sub55, ripples_t_sub54), ripples_t_gradw5(ripples_t_perm0(ripples_t_perm76 + ripples_t_cellw67), ripples_t_sub71, ripples_t_sub74, ripples_t_sub55, ripples_t_sub54)));
    highp float ripples_t_perm78 = ripples_t_perm0(ripples_t_add65 + 1.0);
    highp float ripples_t_sub79 = ripples_t_sub55 - 1.0;
    highp float ripples_t_perm80 = ripples_t_perm0(ripples_t_add69 + 1.0);
    highp float ripples_t_perm81 = ripples_t_perm0(ripples_t_add72 + 1.0);
    highp float ripples_t_perm82 = ripples_t_perm0(ripples_t_add75 + 1.0);
    highp float ripples_t_lerp83 = ripples_t_lerp2(ripples_t_fade58, ripples_t_lerp2(ripples_t_fade60, ripples_t_gradw5(ripples_t_perm0(ripples_t_perm78 + ripples_t_cellw67), ripples_t_sub59, ripples_t_sub57, ripples_t_sub79, ripples_t_sub54), ripples_t_gradw5(ripples_t_perm0(ripples_t_perm80 + ripples_t_cellw67), ripples_t_sub71, ripples_t_sub57, ripples_t_sub79, ripples_t_sub54)), ripples_t_lerp2(ripples_t_fade60, ripples_t_gradw5(ripples_t_perm0(ripples_t_perm81 + ripples_t_cellw67), ripples_t_sub59, ripples_t_sub74, ripples_t_sub79, ripples_t_sub54), ripples_t_gradw5(ripples_t_perm0(ripples_t_perm82 + ripples_t_cellw67), ripples_t_sub71, ripples_t_sub74, ripples_t_sub79, ripples_t_sub54)));
    highp float ripples_t_add84 = ripples_t_cellw67 + 1.0;
    highp float ripples_t_sellt85 = ripples_t_add84 < ripples_t_wp52 - 0.5 ? ripples_t_add84 : 0.0;
    highp float ripples_t_sub86 = ripples_t_sub54 - 1.0;
    highp float ripples_t_lerp87 = ripples_t_lerp2(ripples_t_fade58, ripples_t_lerp2(ripples_t_fade60, ripples_t_gradw5(ripples_t_perm0(ripples_t_perm66 + ripples_t_sellt85), ripples_t_sub59, ripples_t_sub57, ripples_t_sub55, ripples_t_sub86), ripples_t_gradw5(ripples_t_perm0(ripples_t_perm70 + ripples_t_sellt85), ripples_t_sub71, ripples_t_sub57, ripples_t_sub55, ripples_t_sub86)), ripples_t_lerp2(ripples_t_fade60, ripples_t_gradw5(ripples_t_perm0(ripples_t_perm73 + ripples_t_sellt85), ripples_t_sub59, ripples_t_sub74, ripples_t_sub55, ripples_t_sub86), ripples_t_gradw5(ripples_t_perm0(ripples_t_perm76 + ripples_t_sellt85), ripples_t_sub71, ripples_t_sub74, ripples_t_sub55, ripples_t_sub86)));
    highp float ripples_t_lerp88 = ripples_t_lerp2(ripples_t_fade58, ripples_t_lerp2(ripples_t_fade60, ripples_t_gradw5(ripples_t_perm0(ripples_t_perm78 + ripples_t_sellt85), ripples_t_sub59, ripples_t_sub57, ripples_t_sub79, ripples_t_sub86), ripples_t_gradw5(ripples_t_perm0(ripples_t_perm80 + ripples_t_sellt85), ripples_t_sub71, ripples_t_sub57, ripples_t_sub79, ripples_t_sub86)), ripples_t_lerp2(ripples_t_fade60, ripples_t_gradw5(ripples_t_perm0(ripples_t_perm81 + ripples_t_sellt85), ripples_t_sub59, ripples_t_sub74, ripples_t_sub79, ripples_t_sub86), ripples_t_gradw5(ripples_t_perm0(ripples_t_perm82 + ripples_t_sellt85), ripples_t_sub71, ripples_t_sub74, ripples_t_sub79, ripples_t_sub86)));
    return 0.64 * ripples_t_lerp2(ripples_t_fade1(ripples_t_sub54), ripples_t_lerp2(ripples_t_fade56, ripples_t_lerp77, ripples_t_lerp83), ripples_t_lerp2(ripples_t_fade56, ripples_t_lerp87, ripples_t_lerp88));
}

/* pow(x, y) = 2^(y log2 x): x = m 2^e exactly (m in [sqrt 1/2, sqrt 2]), y e in exact parts, log2 m by the atanh series, 2^w by a polynomial */
highp float ripples_t_pow7(highp float ripples_t_x90, highp float ripples_t_y91)
{
    highp float ripples_t_floor92 = floor(ripples_t_y91);
    highp float ripples_t_mul93 = floor(ripples_t_y91 * 256.0 + 0.5) * 0.00390625;
    highp float ripples_t_abs94 = abs(ripples_t_x90);
    highp float ripples_t_sellt95 = ripples_t_abs94 < 1.8446744073709552e+19 ? ripples_t_abs94 : ripples_t_abs94 * 5.421010862427522e-20;
    highp float ripples_t_sellt96 = ripples_t_sellt95 < 4294967296.0 ? ripples_t_sellt95 : ripples_t_sellt95 * 2.3283064365386963e-10;
    highp float ripples_t_sellt97 = ripples_t_sellt96 < 65536.0 ? ripples_t_sellt96 : ripples_t_sellt96 * 1.52587890625e-05;
    highp float ripples_t_sellt98 = ripples_t_sellt97 < 256.0 ? ripples_t_sellt97 : ripples_t_sellt97 * 0.00390625;
    highp float ripples_t_sellt99 = ripples_t_sellt98 < 16.0 ? ripples_t_sellt98 : ripples_t_sellt98 * 0.0625;
    highp float ripples_t_sellt100 = ripples_t_sellt99 < 4.0 ? ripples_t_sellt99 : ripples_t_sellt99 * 0.25;
    highp float ripples_t_sellt101 = ripples_t_sellt100 < 2.0 ? ripples_t_sellt100 : ripples_t_sellt100 * 0.5;
    highp float ripples_t_sellt102 = ripples_t_sellt101 < 1.0842021724855044e-19 ? ripples_t_sellt101 * 1.8446744073709552e+19 : ripples_t_sellt101;
    highp float ripples_t_sellt103 = ripples_t_sellt102 < 1.0842021724855044e-19 ? ripples_t_sellt102 * 1.8446744073709552e+19 : ripples_t_sellt102;
    highp float ripples_t_sellt104 = ripples_t_sellt103 < 4.656612873077393e-10 ? ripples_t_sellt103 * 4294967296.0 : ripples_t_sellt103;
    highp float ripples_t_sellt105 = ripples_t_sellt104 < 3.0517578125e-05 ? ripples_t_sellt104 * 65536.0 : ripples_t_sellt104;
    highp float ripples_t_sellt106 = ripples_t_sellt105 < 0.0078125 ? ripples_t_sellt105 * 256.0 : ripples_t_sellt105;
    highp float ripples_t_sellt107 = ripples_t_sellt106 < 0.125 ? ripples_t_sellt106 * 16.0 : ripples_t_sellt106;
    highp float ripples_t_sellt108 = ripples_t_sellt107 < 0.5 ? ripples_t_sellt107 * 4.0 : ripples_t_sellt107;
    highp float ripples_t_sellt109 = ripples_t_sellt108 < 1.0 ? ripples_t_sellt108 * 2.0 : ripples_t_sellt108;
    highp float ripples_t_sellt110 = ripples_t_abs94 < 1.8446744073709552e+19 ? 0.0 : 64.0;
    highp float ripples_t_sellt111 = ripples_t_sellt95 < 4294967296.0 ? ripples_t_sellt110 : ripples_t_sellt110 + 32.0;
    highp float ripples_t_sellt112 = ripples_t_sellt96 < 65536.0 ? ripples_t_sellt111 : ripples_t_sellt111 + 16.0;
    highp float ripples_t_sellt113 = ripples_t_sellt97 < 256.0 ? ripples_t_sellt112 : ripples_t_sellt112 + 8.0;
    highp float ripples_t_sellt114 = ripples_t_sellt98 < 16.0 ? ripples_t_sellt113 : ripples_t_sellt113 + 4.0;
    highp float ripples_t_sellt115 = ripples_t_sellt99 < 4.0 ? ripples_t_sellt114 : ripples_t_sellt114 + 2.0;
    highp float ripples_t_sellt116 = ripples_t_sellt100 < 2.0 ? ripples_t_sellt115 : ripples_t_sellt115 + 1.0;
    highp float ripples_t_sellt117 = ripples_t_sellt101 < 1.0842021724855044e-19 ? ripples_t_sellt116 - 64.0 : ripples_t_sellt116;
    highp float ripples_t_sellt118 = ripples_t_sellt102 < 1.0842021724855044e-19 ? ripples_t_sellt117 - 64.0 : ripples_t_sellt117;
    highp float ripples_t_sellt119 = ripples_t_sellt103 < 4.656612873077393e-10 ? ripples_t_sellt118 - 32.0 : ripples_t_sellt118;
    highp float ripples_t_sellt120 = ripples_t_sellt104 < 3.0517578125e-05 ? ripples_t_sellt119 - 16.0 : ripples_t_sellt119;
    highp float ripples_t_sellt121 = ripples_t_sellt105 < 0.0078125 ? ripples_t_sellt120 - 8.0 : ripples_t_sellt120;
    highp float ripples_t_sellt122 = ripples_t_sellt106 < 0.125 ? ripples_t_sellt121 - 4.0 : ripples_t_sellt121;
    highp float ripples_t_sellt123 = ripples_t_sellt107 < 0.5 ? ripples_t_sellt122 - 2.0 : ripples_t_sellt122;
    highp float ripples_t_sellt124 = ripples_t_sellt108 < 1.0 ? ripples_t_sellt123 - 1.0 : ripples_t_sellt123;
    highp float ripples_t_sellt125 = 0.0 < ripples_t_abs94 ? (1.4142135381698608 < ripples_t_sellt109 ? ripples_t_sellt124 + 1.0 : ripples_t_sellt124) : (-1000.0);
    highp float ripples_t_mul126 = ripples_t_mul93 * ripples_t_sellt125;
    highp float ripples_t_floor127 = floor(ripples_t_mul126);
    highp float ripples_t_sellt128 = 0.0 < ripples_t_abs94 ? (1.4142135381698608 < ripples_t_sellt109 ? ripples_t_sellt109 * 0.5 : ripples_t_sellt109) : 1.0;
    highp float ripples_t_div129 = (ripples_t_sellt128 - 1.0) / (ripples_t_sellt128 + 1.0);
    highp float ripples_t_mul130 = ripples_t_div129 * ripples_t_div129;
    highp float ripples_t_mul131 = ripples_t_y91 * ((ripples_t_div129 + ripples_t_div129 * ripples_t_mul130 * (((0.1111111119389534 * ripples_t_mul130 + 0.1428571492433548) * ripples_t_mul130 + 0.20000000298023224) * ripples_t_mul130 + 0.3333333432674408)) * 2.885390043258667);
    highp float ripples_t_floor132 = floor(ripples_t_mul131 + 0.5);
    highp float ripples_t_add133 = ripples_t_mul126 - ripples_t_floor127 + (ripples_t_y91 - ripples_t_mul93) * ripples_t_sellt125 + (ripples_t_mul131 - ripples_t_floor132);
    highp float ripples_t_floor134 = floor(ripples_t_add133 + 0.5);
    highp float ripples_t_sub135 = ripples_t_add133 - ripples_t_floor134;
    highp float ripples_t_min136 = min(max(ripples_t_floor134 + ripples_t_floor127 + ripples_t_floor132, (-151.0)), 129.0);
    highp float ripples_t_mul137 = (((((((1.5252733646775596e-05 * ripples_t_sub135 + 0.0001540352968731895) * ripples_t_sub135 + 0.0013333557872101665) * ripples_t_sub135 + 0.009618128649890423) * ripples_t_sub135 + 0.05550410971045494) * ripples_t_sub135 + 0.24022650718688965) * ripples_t_sub135 + 0.6931471824645996) * ripples_t_sub135 + 1.0) * (127.0 < ripples_t_min136 ? (128.0 < ripples_t_min136 ? 4.0 : 2.0) : 1.0);
    highp float ripples_t_min138 = min(ripples_t_min136, 127.0);
    highp float ripples_t_abs139 = abs(ripples_t_min138);
    highp float ripples_t_floor140 = floor(ripples_t_abs139);
    highp float ripples_t_floor141 = floor(ripples_t_abs139 * 0.5);
    highp float ripples_t_floor142 = floor(ripples_t_abs139 * 0.25);
    highp float ripples_t_mul143 = ripples_t_mul137 * (ripples_t_floor140 - 2.0 * floor(ripples_t_floor140 * 0.5) < 0.5 ? 1.0 : (ripples_t_min138 < 0.0 ? 0.5 : 2.0)) * (ripples_t_floor141 - 2.0 * floor(ripples_t_floor141 * 0.5) < 0.5 ? 1.0 : (ripples_t_min138 < 0.0 ? 0.25 : 4.0)) * (ripples_t_floor142 - 2.0 * floor(ripples_t_floor142 * 0.5) < 0.5 ? 1.0 : (ripples_t_min138 < 0.0 ? 0.0625 : 16.0));
    highp float ripples_t_floor144 = floor(ripples_t_abs139 * 0.125);
    highp float ripples_t_floor145 = floor(ripples_t_abs139 * 0.0625);
    highp float ripples_t_floor146 = floor(ripples_t_abs139 * 0.03125);
    highp float ripples_t_mul147 = ripples_t_mul143 * (ripples_t_floor144 - 2.0 * floor(ripples_t_floor144 * 0.5) < 0.5 ? 1.0 : (ripples_t_min138 < 0.0 ? 0.00390625 : 256.0)) * (ripples_t_floor145 - 2.0 * floor(ripples_t_floor145 * 0.5) < 0.5 ? 1.0 : (ripples_t_min138 < 0.0 ? 1.52587890625e-05 : 65536.0)) * (ripples_t_floor146 - 2.0 * floor(ripples_t_floor146 * 0.5) < 0.5 ? 1.0 : (ripples_t_min138 < 0.0 ? 2.3283064365386963e-10 : 4294967296.0));
    highp float ripples_t_floor148 = floor(ripples_t_abs139 * 0.015625);
    highp float ripples_t_floor149 = floor(ripples_t_abs139 * 0.0078125);
    highp float ripples_t_mul150 = ripples_t_mul147 * (ripples_t_floor148 - 2.0 * floor(ripples_t_floor148 * 0.5) < 0.5 ? 1.0 : (ripples_t_min138 < 0.0 ? 5.421010862427522e-20 : 1.8446744073709552e+19)) * (ripples_t_floor149 - 2.0 * floor(ripples_t_floor149 * 0.5) < 0.5 ? 1.0 : (ripples_t_min138 < 0.0 ? 2.938735877055719e-39 : 1.0));
    return ripples_t_x90 < 0.0 ? ((ripples_t_floor92 < ripples_t_y91 ? 0.0 : ripples_t_floor92 - 2.0 * floor(ripples_t_floor92 * 0.5)) < 0.5 ? ripples_t_mul150 : -ripples_t_mul150) : ripples_t_mul150;
}

highp float ripples_t_value(highp vec3 ripples_t_P, highp float ntime)
{
    highp vec3 ripples_t_vscale152 = ripples_t_P * 1.5;
    highp float ripples_t_vx153 = ripples_t_vscale152.x;
    highp float ripples_t_vy154 = ripples_t_vscale152.y;
    highp float ripples_t_vz155 = ripples_t_vscale152.z;
    highp float ripples_t_mul156 = 2.0 * ntime;
    highp vec3 ripples_t_vec157 = vec3(2.0 * (0.5 + 0.5 * ripples_t_snoisew6(ripples_t_vx153, ripples_t_vy154, ripples_t_vz155, ripples_t_mul156, 0.0, 2.0, 0.0)) - 1.0, 2.0 * (0.5 + 0.5 * ripples_t_snoisew6(ripples_t_vx153, ripples_t_vy154, ripples_t_vz155, ripples_t_mul156, 101.0, 2.0, 1.0)) - 1.0, 2.0 * (0.5 + 0.5 * ripples_t_snoisew6(ripples_t_vx153, ripples_t_vy154, ripples_t_vz155, ripples_t_mul156, 203.0, 2.0, 1.0)) - 1.0);
    highp vec3 ripples_t_vadd158 = (ripples_t_P + ripples_t_vec157 * 0.08) * 3.0 + vec3(0.0, 0.0, 0.37);
    highp float ripples_t_mul159 = 3.0 * ntime;
    highp vec3 ripples_t_vscale160 = ripples_t_vadd158 * 2.0;
    highp float ripples_t_div161 = 1.3 * (abs(ripples_t_snoisew6(ripples_t_vadd158.x, ripples_t_vadd158.y, ripples_t_vadd158.z, ripples_t_mul159, 0.0, 3.0, 0.0)) + 0.5 * abs(ripples_t_snoisew6(ripples_t_vscale160.x, ripples_t_vscale160.y, ripples_t_vscale160.z, ripples_t_mul159 * 2.0, 1.0, 3.0, 1.0))) / 0.6;
    highp float ripples_t_v8 = ripples_t_pow7(min(max(min(max(ripples_t_div161, 0.0), 1.0), 0.0), 1.0), 0.35);
    return ripples_t_v8;
}

highp vec3 ripples_t_color(highp vec3 ripples_t_P, highp float ntime)
{
    highp vec3 ripples_t_vscale163 = ripples_t_P * 1.5;
    highp float ripples_t_vx164 = ripples_t_vscale163.x;
    highp float ripples_t_vy165 = ripples_t_vscale163.y;
    highp float ripples_t_vz166 = ripples_t_vscale163.z;
    highp float ripples_t_mul167 = 2.0 * ntime;
    highp vec3 ripples_t_vec168 = vec3(2.0 * (0.5 + 0.5 * ripples_t_snoisew6(ripples_t_vx164, ripples_t_vy165, ripples_t_vz166, ripples_t_mul167, 0.0, 2.0, 0.0)) - 1.0, 2.0 * (0.5 + 0.5 * ripples_t_snoisew6(ripples_t_vx164, ripples_t_vy165, ripples_t_vz166, ripples_t_mul167, 101.0, 2.0, 1.0)) - 1.0, 2.0 * (0.5 + 0.5 * ripples_t_snoisew6(ripples_t_vx164, ripples_t_vy165, ripples_t_vz166, ripples_t_mul167, 203.0, 2.0, 1.0)) - 1.0);
    highp vec3 ripples_t_vadd169 = (ripples_t_P + ripples_t_vec168 * 0.08) * 3.0 + vec3(0.0, 0.0, 0.37);
    highp float ripples_t_mul170 = 3.0 * ntime;
    highp vec3 ripples_t_vscale171 = ripples_t_vadd169 * 2.0;
    highp float ripples_t_div172 = 1.3 * (abs(ripples_t_snoisew6(ripples_t_vadd169.x, ripples_t_vadd169.y, ripples_t_vadd169.z, ripples_t_mul170, 0.0, 3.0, 0.0)) + 0.5 * abs(ripples_t_snoisew6(ripples_t_vscale171.x, ripples_t_vscale171.y, ripples_t_vscale171.z, ripples_t_mul170 * 2.0, 1.0, 3.0, 1.0))) / 0.6;
    highp float ripples_t_mul173 = 2.0 * min(max(ripples_t_pow7(min(max(min(max(ripples_t_div172, 0.0), 1.0), 0.0), 1.0), 0.35), 0.0), 1.0);
    highp float ripples_t_min174 = min(floor(ripples_t_mul173), 1.0);
    highp vec3 ripples_t_vsellt175 = ripples_t_min174 < 1.0 ? vec3(0.9, 1.0, 1.0) : vec3(0.3, 0.7, 0.85);
    highp vec3 ripples_t_vsellt176 = ripples_t_min174 < 1.0 ? vec3(0.3, 0.7, 0.85) : vec3(0.02, 0.25, 0.45);
    highp float ripples_t_sub177 = ripples_t_mul173 - ripples_t_min174;
    highp vec3 ripples_t_vadd178 = ((vec3((-0.45), (-0.5), (-0.5)) + ripples_t_vsellt175 * 1.5 + ripples_t_vsellt176 * (-1.5) + vec3(0.01, 0.125, 0.225)) * ripples_t_sub177 + (vec3(0.9, 1.0, 1.0) + ripples_t_vsellt175 * (-2.5) + ripples_t_vsellt176 * 2.0 + vec3((-0.01), (-0.125), (-0.225)))) * ripples_t_sub177 + (vec3((-0.45), (-0.5), (-0.5)) + ripples_t_vsellt176 * 0.5);
    highp vec3 ripples_t_rgb9 = ripples_t_vadd178 * ripples_t_sub177 + ripples_t_vsellt175;
    return ripples_t_rgb9;
}

