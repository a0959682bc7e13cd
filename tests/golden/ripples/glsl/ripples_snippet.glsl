/* texanim GLSL snippet ta (exact mode: the reference noise): generated, do not edit.
 * GLSL ES 3.00 or GLSL 3.30: paste at file scope, then call
 *   highp float ta_value(highp vec3 P, highp float ntime)  the texture value
 *   highp vec3  ta_color(highp vec3 P, highp float ntime)  its linear RGB colour
 * with ntime the normalised time in [0,1]. Every name starts with ta_; the
 * exposed parameters are uniforms the host sets. Needs highp floats. */

#if defined(GL_ES) && !defined(GL_FRAGMENT_PRECISION_HIGH)
#error "texanim needs highp floats in fragment shaders"
#endif

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float ta_perm0(highp float ta_v11)
{
    highp float ta_imod12 = ta_v11 - 289.0 * floor((ta_v11 + 0.5) / 289.0);
    highp float ta_mul13 = (34.0 * ta_imod12 + 10.0) * ta_imod12;
    return ta_mul13 - 289.0 * floor((ta_mul13 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float ta_fade1(highp float ta_t15)
{
    return ta_t15 * ta_t15 * ta_t15 * (ta_t15 * (ta_t15 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float ta_lerp2(highp float ta_t17, highp float ta_a18, highp float ta_b19)
{
    return ta_a18 + ta_t17 * (ta_b19 - ta_a18);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float ta_cell3(highp float ta_v21, highp float ta_sm22)
{
    highp float ta_add23 = floor(ta_v21) + ta_sm22;
    highp float ta_sub24 = ta_add23 - 289.0 * floor(ta_add23 * 0.0034602076124567475);
    highp float ta_sellt25 = ta_sub24 < 0.0 ? ta_sub24 + 289.0 : ta_sub24;
    return ta_sellt25 < 288.5 ? ta_sellt25 : ta_sellt25 - 289.0;
}

/* the w cell of v mod the period wp plus sw = seed mod wp */
highp float ta_cellw4(highp float ta_v27, highp float ta_sw28, highp float ta_wp29)
{
    highp float ta_add30 = floor(ta_v27) + ta_sw28;
    highp float ta_sub31 = ta_add30 - ta_wp29 * floor(ta_add30 * (1.0 / ta_wp29));
    highp float ta_sellt32 = ta_sub31 < 0.0 ? ta_sub31 + ta_wp29 : ta_sub31;
    return ta_sellt32 < ta_wp29 - 0.5 ? ta_sellt32 : ta_sellt32 - ta_wp29;
}

/* the 4-D gradient h mod 32 (zero on axis h mod 32 / 8, signs from bits 0, 1, 2) dotted with (x, y, z, w) */
highp float ta_gradw5(highp float ta_h34, highp float ta_x35, highp float ta_y36, highp float ta_z37, highp float ta_w38)
{
    highp float ta_imod39 = ta_h34 - 32.0 * floor((ta_h34 + 0.5) / 32.0);
    highp float ta_floor40 = floor(ta_imod39 * 0.125);
    highp float ta_sub41 = ta_imod39 - 8.0 * ta_floor40;
    highp float ta_sellt42 = ta_floor40 < 0.5 ? ta_y36 : ta_x35;
    highp float ta_floor43 = floor(ta_sub41 * 0.5);
    highp float ta_sellt44 = ta_floor40 < 1.5 ? ta_z37 : ta_y36;
    highp float ta_sellt45 = ta_floor40 < 2.5 ? ta_w38 : ta_z37;
    return (ta_sub41 - 2.0 * floor((ta_sub41 + 0.5) / 2.0) < 0.5 ? ta_sellt42 : -ta_sellt42) + (ta_floor43 - 2.0 * floor((ta_floor43 + 0.5) / 2.0) < 0.5 ? ta_sellt44 : -ta_sellt44) + (floor(ta_sub41 * 0.25) < 0.5 ? ta_sellt45 : -ta_sellt45);
}

/* signed 4-D reference noise 0.64 n in [-1,1], periodic in w with the integer period wp; sm the seed mod 289, sw the seed mod wp */
highp float ta_snoisew6(highp float ta_x47, highp float ta_y48, highp float ta_z49, highp float ta_w50, highp float ta_sm51, highp float ta_wp52, highp float ta_sw53)
{
    highp float ta_sub54 = ta_w50 - floor(ta_w50);
    highp float ta_sub55 = ta_z49 - floor(ta_z49);
    highp float ta_fade56 = ta_fade1(ta_sub55);
    highp float ta_sub57 = ta_y48 - floor(ta_y48);
    highp float ta_fade58 = ta_fade1(ta_sub57);
    highp float ta_sub59 = ta_x47 - floor(ta_x47);
    highp float ta_fade60 = ta_fade1(ta_sub59);
    highp float ta_cell61 = ta_cell3(ta_x47, ta_sm51);
    highp float ta_cell62 = ta_cell3(ta_y48, ta_sm51);
    highp float ta_add63 = ta_perm0(ta_cell61) + ta_cell62;
    highp float ta_cell64 = ta_cell3(ta_z49, ta_sm51);
    highp float ta_add65 = ta_perm0(ta_add63) + ta_cell64;
    highp float ta_perm66 = ta_perm0(ta_add65);
    highp float ta_cellw67 = ta_cellw4(ta_w50, ta_sw53, ta_wp52);
    highp float ta_add68 = ta_perm0(ta_cell61 + 1.0) + ta_cell62;
    highp float ta_add69 = ta_perm0(ta_add68) + ta_cell64;
    highp float ta_perm70 = ta_perm0(ta_add69);
    highp float ta_sub71 = ta_sub59 - 1.0;
    highp float ta_add72 = ta_perm0(ta_add63 + 1.0) + ta_cell64;
    highp float ta_perm73 = ta_perm0(ta_add72);
    highp float ta_sub74 = ta_sub57 - 1.0;
    highp float ta_add75 = ta_perm0(ta_add68 + 1.0) + ta_cell64;
    highp float ta_perm76 = ta_perm0(ta_add75);
    highp float ta_lerp77 = ta_lerp2(ta_fade58, ta_lerp2(ta_fade60, ta_gradw5(ta_perm0(ta_perm66 + ta_cellw67), ta_sub59, ta_sub57, ta_sub55, ta_sub54), ta_gradw5(ta_perm0(ta_perm70 + ta_cellw67), ta_sub71, ta_sub57, ta_sub55, ta_sub54)), ta_lerp2(ta_fade60, ta_gradw5(ta_perm0(ta_perm73 + ta_cellw67), ta_sub59, ta_sub74, ta_sub55, ta_sub54), ta_gradw5(ta_perm0(ta_perm76 + ta_cellw67), ta_sub71, ta_sub74, ta_sub55, ta_sub54)));
    highp float ta_perm78 = ta_perm0(ta_add65 + 1.0);
    highp float ta_sub79 = ta_sub55 - 1.0;
    highp float ta_perm80 = ta_perm0(ta_add69 + 1.0);
    highp float ta_perm81 = ta_perm0(ta_add72 + 1.0);
    highp float ta_perm82 = ta_perm0(ta_add75 + 1.0);
    highp float ta_lerp83 = ta_lerp2(ta_fade58, ta_lerp2(ta_fade60, ta_gradw5(ta_perm0(ta_perm78 + ta_cellw67), ta_sub59, ta_sub57, ta_sub79, ta_sub54), ta_gradw5(ta_perm0(ta_perm80 + ta_cellw67), ta_sub71, ta_sub57, ta_sub79, ta_sub54)), ta_lerp2(ta_fade60, ta_gradw5(ta_perm0(ta_perm81 + ta_cellw67), ta_sub59, ta_sub74, ta_sub79, ta_sub54), ta_gradw5(ta_perm0(ta_perm82 + ta_cellw67), ta_sub71, ta_sub74, ta_sub79, ta_sub54)));
    highp float ta_add84 = ta_cellw67 + 1.0;
    highp float ta_sellt85 = ta_add84 < ta_wp52 - 0.5 ? ta_add84 : 0.0;
    highp float ta_sub86 = ta_sub54 - 1.0;
    highp float ta_lerp87 = ta_lerp2(ta_fade58, ta_lerp2(ta_fade60, ta_gradw5(ta_perm0(ta_perm66 + ta_sellt85), ta_sub59, ta_sub57, ta_sub55, ta_sub86), ta_gradw5(ta_perm0(ta_perm70 + ta_sellt85), ta_sub71, ta_sub57, ta_sub55, ta_sub86)), ta_lerp2(ta_fade60, ta_gradw5(ta_perm0(ta_perm73 + ta_sellt85), ta_sub59, ta_sub74, ta_sub55, ta_sub86), ta_gradw5(ta_perm0(ta_perm76 + ta_sellt85), ta_sub71, ta_sub74, ta_sub55, ta_sub86)));
    highp float ta_lerp88 = ta_lerp2(ta_fade58, ta_lerp2(ta_fade60, ta_gradw5(ta_perm0(ta_perm78 + ta_sellt85), ta_sub59, ta_sub57, ta_sub79, ta_sub86), ta_gradw5(ta_perm0(ta_perm80 + ta_sellt85), ta_sub71, ta_sub57, ta_sub79, ta_sub86)), ta_lerp2(ta_fade60, ta_gradw5(ta_perm0(ta_perm81 + ta_sellt85), ta_sub59, ta_sub74, ta_sub79, ta_sub86), ta_gradw5(ta_perm0(ta_perm82 + ta_sellt85), ta_sub71, ta_sub74, ta_sub79, ta_sub86)));
    return 0.64 * ta_lerp2(ta_fade1(ta_sub54), ta_lerp2(ta_fade56, ta_lerp77, ta_lerp83), ta_lerp2(ta_fade56, ta_lerp87, ta_lerp88));
}

/* pow(x, y) = 2^(y log2 x): x = m 2^e exactly (m in [sqrt 1/2, sqrt 2]), y e in exact parts, log2 m by the atanh series, 2^w by a polynomial */
highp float ta_pow7(highp float ta_x90, highp float ta_y91)
{
    highp float ta_floor92 = floor(ta_y91);
    highp float ta_mul93 = floor(ta_y91 * 256.0 + 0.5) * 0.00390625;
    highp float ta_abs94 = abs(ta_x90);
    highp float ta_sellt95 = ta_abs94 < 1.8446744073709552e+19 ? ta_abs94 : ta_abs94 * 5.421010862427522e-20;
    highp float ta_sellt96 = ta_sellt95 < 4294967296.0 ? ta_sellt95 : ta_sellt95 * 2.3283064365386963e-10;
    highp float ta_sellt97 = ta_sellt96 < 65536.0 ? ta_sellt96 : ta_sellt96 * 1.52587890625e-05;
    highp float ta_sellt98 = ta_sellt97 < 256.0 ? ta_sellt97 : ta_sellt97 * 0.00390625;
    highp float ta_sellt99 = ta_sellt98 < 16.0 ? ta_sellt98 : ta_sellt98 * 0.0625;
    highp float ta_sellt100 = ta_sellt99 < 4.0 ? ta_sellt99 : ta_sellt99 * 0.25;
    highp float ta_sellt101 = ta_sellt100 < 2.0 ? ta_sellt100 : ta_sellt100 * 0.5;
    highp float ta_sellt102 = ta_sellt101 < 1.0842021724855044e-19 ? ta_sellt101 * 1.8446744073709552e+19 : ta_sellt101;
    highp float ta_sellt103 = ta_sellt102 < 1.0842021724855044e-19 ? ta_sellt102 * 1.8446744073709552e+19 : ta_sellt102;
    highp float ta_sellt104 = ta_sellt103 < 4.656612873077393e-10 ? ta_sellt103 * 4294967296.0 : ta_sellt103;
    highp float ta_sellt105 = ta_sellt104 < 3.0517578125e-05 ? ta_sellt104 * 65536.0 : ta_sellt104;
    highp float ta_sellt106 = ta_sellt105 < 0.0078125 ? ta_sellt105 * 256.0 : ta_sellt105;
    highp float ta_sellt107 = ta_sellt106 < 0.125 ? ta_sellt106 * 16.0 : ta_sellt106;
    highp float ta_sellt108 = ta_sellt107 < 0.5 ? ta_sellt107 * 4.0 : ta_sellt107;
    highp float ta_sellt109 = ta_sellt108 < 1.0 ? ta_sellt108 * 2.0 : ta_sellt108;
    highp float ta_sellt110 = ta_abs94 < 1.8446744073709552e+19 ? 0.0 : 64.0;
    highp float ta_sellt111 = ta_sellt95 < 4294967296.0 ? ta_sellt110 : ta_sellt110 + 32.0;
    highp float ta_sellt112 = ta_sellt96 < 65536.0 ? ta_sellt111 : ta_sellt111 + 16.0;
    highp float ta_sellt113 = ta_sellt97 < 256.0 ? ta_sellt112 : ta_sellt112 + 8.0;
    highp float ta_sellt114 = ta_sellt98 < 16.0 ? ta_sellt113 : ta_sellt113 + 4.0;
    highp float ta_sellt115 = ta_sellt99 < 4.0 ? ta_sellt114 : ta_sellt114 + 2.0;
    highp float ta_sellt116 = ta_sellt100 < 2.0 ? ta_sellt115 : ta_sellt115 + 1.0;
    highp float ta_sellt117 = ta_sellt101 < 1.0842021724855044e-19 ? ta_sellt116 - 64.0 : ta_sellt116;
    highp float ta_sellt118 = ta_sellt102 < 1.0842021724855044e-19 ? ta_sellt117 - 64.0 : ta_sellt117;
    highp float ta_sellt119 = ta_sellt103 < 4.656612873077393e-10 ? ta_sellt118 - 32.0 : ta_sellt118;
    highp float ta_sellt120 = ta_sellt104 < 3.0517578125e-05 ? ta_sellt119 - 16.0 : ta_sellt119;
    highp float ta_sellt121 = ta_sellt105 < 0.0078125 ? ta_sellt120 - 8.0 : ta_sellt120;
    highp float ta_sellt122 = ta_sellt106 < 0.125 ? ta_sellt121 - 4.0 : ta_sellt121;
    highp float ta_sellt123 = ta_sellt107 < 0.5 ? ta_sellt122 - 2.0 : ta_sellt122;
    highp float ta_sellt124 = ta_sellt108 < 1.0 ? ta_sellt123 - 1.0 : ta_sellt123;
    highp float ta_sellt125 = 0.0 < ta_abs94 ? (1.4142135381698608 < ta_sellt109 ? ta_sellt124 + 1.0 : ta_sellt124) : (-1000.0);
    highp float ta_mul126 = ta_mul93 * ta_sellt125;
    highp float ta_floor127 = floor(ta_mul126);
    highp float ta_sellt128 = 0.0 < ta_abs94 ? (1.4142135381698608 < ta_sellt109 ? ta_sellt109 * 0.5 : ta_sellt109) : 1.0;
    highp float ta_div129 = (ta_sellt128 - 1.0) / (ta_sellt128 + 1.0);
    highp float ta_mul130 = ta_div129 * ta_div129;
    highp float ta_mul131 = ta_y91 * ((ta_div129 + ta_div129 * ta_mul130 * (((0.1111111119389534 * ta_mul130 + 0.1428571492433548) * ta_mul130 + 0.20000000298023224) * ta_mul130 + 0.3333333432674408)) * 2.885390043258667);
    highp float ta_floor132 = floor(ta_mul131 + 0.5);
    highp float ta_add133 = ta_mul126 - ta_floor127 + (ta_y91 - ta_mul93) * ta_sellt125 + (ta_mul131 - ta_floor132);
    highp float ta_floor134 = floor(ta_add133 + 0.5);
    highp float ta_sub135 = ta_add133 - ta_floor134;
    highp float ta_min136 = min(max(ta_floor134 + ta_floor127 + ta_floor132, (-151.0)), 129.0);
    highp float ta_mul137 = (((((((1.5252733646775596e-05 * ta_sub135 + 0.0001540352968731895) * ta_sub135 + 0.0013333557872101665) * ta_sub135 + 0.009618128649890423) * ta_sub135 + 0.05550410971045494) * ta_sub135 + 0.24022650718688965) * ta_sub135 + 0.6931471824645996) * ta_sub135 + 1.0) * (127.0 < ta_min136 ? (128.0 < ta_min136 ? 4.0 : 2.0) : 1.0);
    highp float ta_min138 = min(ta_min136, 127.0);
    highp float ta_abs139 = abs(ta_min138);
    highp float ta_floor140 = floor(ta_abs139);
    highp float ta_floor141 = floor(ta_abs139 * 0.5);
    highp float ta_floor142 = floor(ta_abs139 * 0.25);
    highp float ta_mul143 = ta_mul137 * (ta_floor140 - 2.0 * floor(ta_floor140 * 0.5) < 0.5 ? 1.0 : (ta_min138 < 0.0 ? 0.5 : 2.0)) * (ta_floor141 - 2.0 * floor(ta_floor141 * 0.5) < 0.5 ? 1.0 : (ta_min138 < 0.0 ? 0.25 : 4.0)) * (ta_floor142 - 2.0 * floor(ta_floor142 * 0.5) < 0.5 ? 1.0 : (ta_min138 < 0.0 ? 0.0625 : 16.0));
    highp float ta_floor144 = floor(ta_abs139 * 0.125);
    highp float ta_floor145 = floor(ta_abs139 * 0.0625);
    highp float ta_floor146 = floor(ta_abs139 * 0.03125);
    highp float ta_mul147 = ta_mul143 * (ta_floor144 - 2.0 * floor(ta_floor144 * 0.5) < 0.5 ? 1.0 : (ta_min138 < 0.0 ? 0.00390625 : 256.0)) * (ta_floor145 - 2.0 * floor(ta_floor145 * 0.5) < 0.5 ? 1.0 : (ta_min138 < 0.0 ? 1.52587890625e-05 : 65536.0)) * (ta_floor146 - 2.0 * floor(ta_floor146 * 0.5) < 0.5 ? 1.0 : (ta_min138 < 0.0 ? 2.3283064365386963e-10 : 4294967296.0));
    highp float ta_floor148 = floor(ta_abs139 * 0.015625);
    highp float ta_floor149 = floor(ta_abs139 * 0.0078125);
    highp float ta_mul150 = ta_mul147 * (ta_floor148 - 2.0 * floor(ta_floor148 * 0.5) < 0.5 ? 1.0 : (ta_min138 < 0.0 ? 5.421010862427522e-20 : 1.8446744073709552e+19)) * (ta_floor149 - 2.0 * floor(ta_floor149 * 0.5) < 0.5 ? 1.0 : (ta_min138 < 0.0 ? 2.938735877055719e-39 : 1.0));
    return ta_x90 < 0.0 ? ((ta_floor92 < ta_y91 ? 0.0 : ta_floor92 - 2.0 * floor(ta_floor92 * 0.5)) < 0.5 ? ta_mul150 : -ta_mul150) : ta_mul150;
}

highp float ta_value(highp vec3 ta_P, highp float ntime)
{
    highp vec3 ta_vscale152 = ta_P * 1.5;
    highp float ta_vx153 = ta_vscale152.x;
    highp float ta_vy154 = ta_vscale152.y;
    highp float ta_vz155 = ta_vscale152.z;
    highp float ta_mul156 = 2.0 * ntime;
    highp vec3 ta_vec157 = vec3(2.0 * (0.5 + 0.5 * ta_snoisew6(ta_vx153, ta_vy154, ta_vz155, ta_mul156, 0.0, 2.0, 0.0)) - 1.0, 2.0 * (0.5 + 0.5 * ta_snoisew6(ta_vx153, ta_vy154, ta_vz155, ta_mul156, 101.0, 2.0, 1.0)) - 1.0, 2.0 * (0.5 + 0.5 * ta_snoisew6(ta_vx153, ta_vy154, ta_vz155, ta_mul156, 203.0, 2.0, 1.0)) - 1.0);
    highp vec3 ta_vadd158 = (ta_P + ta_vec157 * 0.08) * 3.0 + vec3(0.0, 0.0, 0.37);
    highp float ta_mul159 = 3.0 * ntime;
    highp vec3 ta_vscale160 = ta_vadd158 * 2.0;
    highp float ta_div161 = 1.3 * (abs(ta_snoisew6(ta_vadd158.x, ta_vadd158.y, ta_vadd158.z, ta_mul159, 0.0, 3.0, 0.0)) + 0.5 * abs(ta_snoisew6(ta_vscale160.x, ta_vscale160.y, ta_vscale160.z, ta_mul159 * 2.0, 1.0, 3.0, 1.0))) / 0.6;
    highp float ta_v8 = ta_pow7(min(max(min(max(ta_div161, 0.0), 1.0), 0.0), 1.0), 0.35);
    return ta_v8;
}

highp vec3 ta_color(highp vec3 ta_P, highp float ntime)
{
    highp vec3 ta_vscale163 = ta_P * 1.5;
    highp float ta_vx164 = ta_vscale163.x;
    highp float ta_vy165 = ta_vscale163.y;
    highp float ta_vz166 = ta_vscale163.z;
    highp float ta_mul167 = 2.0 * ntime;
    highp vec3 ta_vec168 = vec3(2.0 * (0.5 + 0.5 * ta_snoisew6(ta_vx164, ta_vy165, ta_vz166, ta_mul167, 0.0, 2.0, 0.0)) - 1.0, 2.0 * (0.5 + 0.5 * ta_snoisew6(ta_vx164, ta_vy165, ta_vz166, ta_mul167, 101.0, 2.0, 1.0)) - 1.0, 2.0 * (0.5 + 0.5 * ta_snoisew6(ta_vx164, ta_vy165, ta_vz166, ta_mul167, 203.0, 2.0, 1.0)) - 1.0);
    highp vec3 ta_vadd169 = (ta_P + ta_vec168 * 0.08) * 3.0 + vec3(0.0, 0.0, 0.37);
    highp float ta_mul170 = 3.0 * ntime;
    highp vec3 ta_vscale171 = ta_vadd169 * 2.0;
    highp float ta_div172 = 1.3 * (abs(ta_snoisew6(ta_vadd169.x, ta_vadd169.y, ta_vadd169.z, ta_mul170, 0.0, 3.0, 0.0)) + 0.5 * abs(ta_snoisew6(ta_vscale171.x, ta_vscale171.y, ta_vscale171.z, ta_mul170 * 2.0, 1.0, 3.0, 1.0))) / 0.6;
    highp float ta_mul173 = 2.0 * min(max(ta_pow7(min(max(min(max(ta_div172, 0.0), 1.0), 0.0), 1.0), 0.35), 0.0), 1.0);
    highp float ta_min174 = min(floor(ta_mul173), 1.0);
    highp vec3 ta_vsellt175 = ta_min174 < 1.0 ? vec3(0.9, 1.0, 1.0) : vec3(0.3, 0.7, 0.85);
    highp vec3 ta_vsellt176 = ta_min174 < 1.0 ? vec3(0.3, 0.7, 0.85) : vec3(0.02, 0.25, 0.45);
    highp float ta_sub177 = ta_mul173 - ta_min174;
    highp vec3 ta_vadd178 = ((vec3((-0.45), (-0.5), (-0.5)) + ta_vsellt175 * 1.5 + ta_vsellt176 * (-1.5) + vec3(0.01, 0.125, 0.225)) * ta_sub177 + (vec3(0.9, 1.0, 1.0) + ta_vsellt175 * (-2.5) + ta_vsellt176 * 2.0 + vec3((-0.01), (-0.125), (-0.225)))) * ta_sub177 + (vec3((-0.45), (-0.5), (-0.5)) + ta_vsellt176 * 0.5);
    highp vec3 ta_rgb9 = ta_vadd178 * ta_sub177 + ta_vsellt175;
    return ta_rgb9;
}

