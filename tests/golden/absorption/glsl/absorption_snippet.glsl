/* texanim GLSL snippet absorption_t (exact mode: the reference noise): generated, do not edit.
 * GLSL ES 3.00 or GLSL 3.30: paste at file scope, then call
 *   highp float absorption_t_value(highp vec3 P, highp float ntime)  the texture value
 *   highp vec3  absorption_t_color(highp vec3 P, highp float ntime)  its linear RGB colour
 * with ntime the normalised time in [0,1]. Every name starts with absorption_t_; the
 * exposed parameters are uniforms the host sets. Needs highp floats. */

#if defined(GL_ES) && !defined(GL_FRAGMENT_PRECISION_HIGH)
#error "texanim needs highp floats in fragment shaders"
#endif

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float absorption_t_perm0(highp float absorption_t_v10)
{
    highp float absorption_t_imod11 = absorption_t_v10 - 289.0 * floor((absorption_t_v10 + 0.5) / 289.0);
    highp float absorption_t_mul12 = (34.0 * absorption_t_imod11 + 10.0) * absorption_t_imod11;
    return absorption_t_mul12 - 289.0 * floor((absorption_t_mul12 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float absorption_t_fade1(highp float absorption_t_t14)
{
    return absorption_t_t14 * absorption_t_t14 * absorption_t_t14 * (absorption_t_t14 * (absorption_t_t14 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float absorption_t_lerp2(highp float absorption_t_t16, highp float absorption_t_a17, highp float absorption_t_b18)
{
    return absorption_t_a17 + absorption_t_t16 * (absorption_t_b18 - absorption_t_a17);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float absorption_t_cell3(highp float absorption_t_v20, highp float absorption_t_sm21)
{
    highp float absorption_t_add22 = floor(absorption_t_v20) + absorption_t_sm21;
    highp float absorption_t_sub23 = absorption_t_add22 - 289.0 * floor(absorption_t_add22 * 0.0034602076124567475);
    highp float absorption_t_sellt24 = absorption_t_sub23 < 0.0 ? absorption_t_sub23 + 289.0 : absorption_t_sub23;
    return absorption_t_sellt24 < 288.5 ? absorption_t_sellt24 : absorption_t_sellt24 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
highp float absorption_t_grad4(highp float absorption_t_h26, highp float absorption_t_x27, highp float absorption_t_y28, highp float absorption_t_z29)
{
    highp float absorption_t_imod30 = absorption_t_h26 - 16.0 * floor((absorption_t_h26 + 0.5) / 16.0);
    highp float absorption_t_imod31 = absorption_t_imod30 - 2.0 * floor((absorption_t_imod30 + 0.5) / 2.0);
    highp float absorption_t_sellt32 = absorption_t_imod30 < 7.5 ? absorption_t_x27 : absorption_t_y28;
    highp float absorption_t_floor33 = floor(absorption_t_imod30 * 0.5);
    highp float absorption_t_sellt34 = absorption_t_imod30 < 3.5 ? absorption_t_y28 : (absorption_t_imod30 < 11.5 ? absorption_t_z29 : (absorption_t_imod31 < 0.5 ? absorption_t_x27 : absorption_t_z29));
    return (absorption_t_imod31 < 0.5 ? absorption_t_sellt32 : -absorption_t_sellt32) + (absorption_t_floor33 - 2.0 * floor((absorption_t_floor33 + 0.5) / 2.0) < 0.5 ? absorption_t_sellt34 : -absorption_t_sellt34);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
highp float absorption_t_snoise5(highp float absorption_t_x36, highp float absorption_t_y37, highp float absorption_t_z38, highp float absorption_t_sm39)
{
    highp float absorption_t_sub40 = absorption_t_z38 - floor(absorption_t_z38);
    highp float absorption_t_sub41 = absorption_t_y37 - floor(absorption_t_y37);
    highp float absorption_t_fade42 = absorption_t_fade1(absorption_t_sub41);
    highp float absorption_t_sub43 = absorption_t_x36 - floor(absorption_t_x36);
    highp float absorption_t_fade44 = absorption_t_fade1(absorption_t_sub43);
    highp float absorption_t_cell45 = absorption_t_cell3(absorption_t_x36, absorption_t_sm39);
    highp float absorption_t_cell46 = absorption_t_cell3(absorption_t_y37, absorption_t_sm39);
    highp float absorption_t_add47 = absorption_t_perm0(absorption_t_cell45) + absorption_t_cell46;
    highp float absorption_t_cell48 = absorption_t_cell3(absorption_t_z38, absorption_t_sm39);
    highp float absorption_t_add49 = absorption_t_perm0(absorption_t_add47) + absorption_t_cell48;
    highp float absorption_t_add50 = absorption_t_perm0(absorption_t_cell45 + 1.0) + absorption_t_cell46;
    highp float absorption_t_add51 = absorption_t_perm0(absorption_t_add50) + absorption_t_cell48;
    highp float absorption_t_sub52 = absorption_t_sub43 - 1.0;
    highp float absorption_t_add53 = absorption_t_perm0(absorption_t_add47 + 1.0) + absorption_t_cell48;
    highp float absorption_t_sub54 = absorption_t_sub41 - 1.0;
    highp float absorption_t_add55 = absorption_t_perm0(absorption_t_add50 + 1.0) + absorption_t_cell48;
    highp float absorption_t_sub56 = absorption_t_sub40 - 1.0;
    highp float absorption_t_lerp57 = absorption_t_lerp2(absorption_t_fade42, absorption_t_lerp2(absorption_t_fade44, absorption_t_grad4(absorption_t_perm0(absorption_t_add49 + 1.0), absorption_t_sub43, absorption_t_sub41, absorption_t_sub56), absorption_t_grad4(absorption_t_perm0(absorption_t_add51 + 1.0), absorption_t_sub52, absorption_t_sub41, absorption_t_sub56)), absorption_t_lerp2(absorption_t_fade44, absorption_t_grad4(absorption_t_perm0(absorption_t_add53 + 1.0), absorption_t_sub43, absorption_t_sub54, absorption_t_sub56), absorption_t_grad4(absorption_t_perm0(absorption_t_add55 + 1.0), absorption_t_sub52, absorption_t_sub54, absorption_t_sub56)));
    return 0.96 * absorption_t_lerp2(absorption_t_fade1(absorption_t_sub40), absorption_t_lerp2(absorption_t_fade42, absorption_t_lerp2(absorption_t_fade44, absorption_t_grad4(absorption_t_perm0(absorption_t_add49), absorption_t_sub43, absorption_t_sub41, absorption_t_sub40), absorption_t_grad4(absorption_t_perm0(absorption_t_add51), absorption_t_sub52, absorption_t_sub41, absorption_t_sub40)), absorption_t_lerp2(absorption_t_fade44, absorption_t_grad4(absorption_t_perm0(absorption_t_add53), absorption_t_sub43, absorption_t_sub54, absorption_t_sub40), absorption_t_grad4(absorption_t_perm0(absorption_t_add55), absorption_t_sub52, absorption_t_sub54, absorption_t_sub40))), absorption_t_lerp57);
}

/* pow(x, y) = 2^(y log2 x): x = m 2^e exactly (m in [sqrt 1/2, sqrt 2]), y e in exact parts, log2 m by the atanh series, 2^w by a polynomial */
highp float absorption_t_pow6(highp float absorption_t_x59, highp float absorption_t_y60)
{
    highp float absorption_t_floor61 = floor(absorption_t_y60);
    highp float absorption_t_mul62 = floor(absorption_t_y60 * 256.0 + 0.5) * 0.00390625;
    highp float absorption_t_abs63 = abs(absorption_t_x59);
    highp float absorption_t_sellt64 = absorption_t_abs63 < 1.8446744073709552e+19 ? absorption_t_abs63 : absorption_t_abs63 * 5.421010862427522e-20;
    highp float absorption_t_sellt65 = absorption_t_sellt64 < 4294967296.0 ? absorption_t_sellt64 : absorption_t_sellt64 * 2.3283064365386963e-10;
    highp float absorption_t_sellt66 = absorption_t_sellt65 < 65536.0 ? absorption_t_sellt65 : absorption_t_sellt65 * 1.52587890625e-05;
    highp float absorption_t_sellt67 = absorption_t_sellt66 < 256.0 ? absorption_t_sellt66 : absorption_t_sellt66 * 0.00390625;
    highp float absorption_t_sellt68 = absorption_t_sellt67 < 16.0 ? absorption_t_sellt67 : absorption_t_sellt67 * 0.0625;
    highp float absorption_t_sellt69 = absorption_t_sellt68 < 4.0 ? absorption_t_sellt68 : absorption_t_sellt68 * 0.25;
    highp float absorption_t_sellt70 = absorption_t_sellt69 < 2.0 ? absorption_t_sellt69 : absorption_t_sellt69 * 0.5;
    highp float absorption_t_sellt71 = absorption_t_sellt70 < 1.0842021724855044e-19 ? absorption_t_sellt70 * 1.8446744073709552e+19 : absorption_t_sellt70;
    highp float absorption_t_sellt72 = absorption_t_sellt71 < 1.0842021724855044e-19 ? absorption_t_sellt71 * 1.8446744073709552e+19 : absorption_t_sellt71;
    highp float absorption_t_sellt73 = absorption_t_sellt72 < 4.656612873077393e-10 ? absorption_t_sellt72 * 4294967296.0 : absorption_t_sellt72;
    highp float absorption_t_sellt74 = absorption_t_sellt73 < 3.0517578125e-05 ? absorption_t_sellt73 * 65536.0 : absorption_t_sellt73;
    highp float absorption_t_sellt75 = absorption_t_sellt74 < 0.0078125 ? absorption_t_sellt74 * 256.0 : absorption_t_sellt74;
    highp float absorption_t_sellt76 = absorption_t_sellt75 < 0.125 ? absorption_t_sellt75 * 16.0 : absorption_t_sellt75;
    highp float absorption_t_sellt77 = absorption_t_sellt76 < 0.5 ? absorption_t_sellt76 * 4.0 : absorption_t_sellt76;
    highp float absorption_t_sellt78 = absorption_t_sellt77 < 1.0 ? absorption_t_sellt77 * 2.0 : absorption_t_sellt77;
    highp float absorption_t_sellt79 = absorption_t_abs63 < 1.8446744073709552e+19 ? 0.0 : 64.0;
    highp float absorption_t_sellt80 = absorption_t_sellt64 < 4294967296.0 ? absorption_t_sellt79 : absorption_t_sellt79 + 32.0;
    highp float absorption_t_sellt81 = absorption_t_sellt65 < 65536.0 ? absorption_t_sellt80 : absorption_t_sellt80 + 16.0;
    highp float absorption_t_sellt82 = absorption_t_sellt66 < 256.0 ? absorption_t_sellt81 : absorption_t_sellt81 + 8.0;
    highp float absorption_t_sellt83 = absorption_t_sellt67 < 16.0 ? absorption_t_sellt82 : absorption_t_sellt82 + 4.0;
    highp float absorption_t_sellt84 = absorption_t_sellt68 < 4.0 ? absorption_t_sellt83 : absorption_t_sellt83 + 2.0;
    highp float absorption_t_sellt85 = absorption_t_sellt69 < 2.0 ? absorption_t_sellt84 : absorption_t_sellt84 + 1.0;
    highp float absorption_t_sellt86 = absorption_t_sellt70 < 1.0842021724855044e-19 ? absorption_t_sellt85 - 64.0 : absorption_t_sellt85;
    highp float absorption_t_sellt87 = absorption_t_sellt71 < 1.0842021724855044e-19 ? absorption_t_sellt86 - 64.0 : absorption_t_sellt86;
    highp float absorption_t_sellt88 = absorption_t_sellt72 < 4.656612873077393e-10 ? absorption_t_sellt87 - 32.0 : absorption_t_sellt87;
    highp float absorption_t_sellt89 = absorption_t_sellt73 < 3.0517578125e-05 ? absorption_t_sellt88 - 16.0 : absorption_t_sellt88;
    highp float absorption_t_sellt90 = absorption_t_sellt74 < 0.0078125 ? absorption_t_sellt89 - 8.0 : absorption_t_sellt89;
    highp float absorption_t_sellt91 = absorption_t_sellt75 < 0.125 ? absorption_t_sellt90 - 4.0 : absorption_t_sellt90;
    highp float absorption_t_sellt92 = absorption_t_sellt76 < 0.5 ? absorption_t_sellt91 - 2.0 : absorption_t_sellt91;
    highp float absorption_t_sellt93 = absorption_t_sellt77 < 1.0 ? absorption_t_sellt92 - 1.0 : absorption_t_sellt92;
    highp float absorption_t_sellt94 = 0.0 < absorption_t_abs63 ? (1.4142135381698608 < absorption_t_sellt78 ? absorption_t_sellt93 + 1.0 : absorption_t_sellt93) : (-1000.0);
    highp float absorption_t_mul95 = absorption_t_mul62 * absorption_t_sellt94;
    highp float absorption_t_floor96 = floor(absorption_t_mul95);
    highp float absorption_t_sellt97 = 0.0 < absorption_t_abs63 ? (1.4142135381698608 < absorption_t_sellt78 ? absorption_t_sellt78 * 0.5 : absorption_t_sellt78) : 1.0;
    highp float absorption_t_div98 = (absorption_t_sellt97 - 1.0) / (absorption_t_sellt97 + 1.0);
    highp float absorption_t_mul99 = absorption_t_div98 * absorption_t_div98;
    highp float absorption_t_mul100 = absorption_t_y60 * ((absorption_t_div98 + absorption_t_div98 * absorption_t_mul99 * (((0.1111111119389534 * absorption_t_mul99 + 0.1428571492433548) * absorption_t_mul99 + 0.20000000298023224) * absorption_t_mul99 + 0.3333333432674408)) * 2.885390043258667);
    highp float absorption_t_floor101 = floor(absorption_t_mul100 + 0.5);
    highp float absorption_t_add102 = absorption_t_mul95 - absorption_t_floor96 + (absorption_t_y60 - absorption_t_mul62) * absorption_t_sellt94 + (absorption_t_mul100 - absorption_t_floor101);
    highp float absorption_t_floor103 = floor(absorption_t_add102 + 0.5);
    highp float absorption_t_sub104 = absorption_t_add102 - absorption_t_floor103;
    highp float absorption_t_min105 = min(max(absorption_t_floor103 + absorption_t_floor96 + absorption_t_floor101, (-151.0)), 129.0);
    highp float absorption_t_mul106 = (((((((1.5252733646775596e-05 * absorption_t_sub104 + 0.0001540352968731895) * absorption_t_sub104 + 0.0013333557872101665) * absorption_t_sub104 + 0.009618128649890423) * absorption_t_sub104 + 0.05550410971045494) * absorption_t_sub104 + 0.24022650718688965) * absorption_t_sub104 + 0.6931471824645996) * absorption_t_sub104 + 1.0) * (127.0 < absorption_t_min105 ? (128.0 < absorption_t_min105 ? 4.0 : 2.0) : 1.0);
    highp float absorption_t_min107 = min(absorption_t_min105, 127.0);
    highp float absorption_t_abs108 = abs(absorption_t_min107);
    highp float absorption_t_floor109 = floor(absorption_t_abs108);
    highp float absorption_t_floor110 = floor(absorption_t_abs108 * 0.5);
    highp float absorption_t_floor111 = floor(absorption_t_abs108 * 0.25);
    highp float absorption_t_mul112 = absorption_t_mul106 * (absorption_t_floor109 - 2.0 * floor(absorption_t_floor109 * 0.5) < 0.5 ? 1.0 : (absorption_t_min107 < 0.0 ? 0.5 : 2.0)) * (absorption_t_floor110 - 2.0 * floor(absorption_t_floor110 * 0.5) < 0.5 ? 1.0 : (absorption_t_min107 < 0.0 ? 0.25 : 4.0)) * (absorption_t_floor111 - 2.0 * floor(absorption_t_floor111 * 0.5) < 0.5 ? 1.0 : (absorption_t_min107 < 0.0 ? 0.0625 : 16.0));
    highp float absorption_t_floor113 = floor(absorption_t_abs108 * 0.125);
    highp float absorption_t_floor114 = floor(absorption_t_abs108 * 0.0625);
    highp float absorption_t_floor115 = floor(absorption_t_abs108 * 0.03125);
    highp float absorption_t_mul116 = absorption_t_mul112 * (absorption_t_floor113 - 2.0 * floor(absorption_t_floor113 * 0.5) < 0.5 ? 1.0 : (absorption_t_min107 < 0.0 ? 0.00390625 : 256.0)) * (absorption_t_floor114 - 2.0 * floor(absorption_t_floor114 * 0.5) < 0.5 ? 1.0 : (absorption_t_min107 < 0.0 ? 1.52587890625e-05 : 65536.0)) * (absorption_t_floor115 - 2.0 * floor(absorption_t_floor115 * 0.5) < 0.5 ? 1.0 : (absorption_t_min107 < 0.0 ? 2.3283064365386963e-10 : 4294967296.0));
    highp float absorption_t_floor117 = floor(absorption_t_abs108 * 0.015625);
    highp float absorption_t_floor118 = floor(absorption_t_abs108 * 0.0078125);
    highp float absorption_t_mul119 = absorption_t_mul116 * (absorption_t_floor117 - 2.0 * floor(absorption_t_floor117 * 0.5) < 0.5 ? 1.0 : (absorption_t_min107 < 0.0 ? 5.421010862427522e-20 : 1.8446744073709552e+19)) * (absorption_t_floor118 - 2.0 * floor(absorption_t_floor118 * 0.5) < 0.5 ? 1.0 : (absorption_t_min107 < 0.0 ? 2.938735877055719e-39 : 1.0));
    return absorption_t_x59 < 0.0 ? ((absorption_t_floor61 < absorption_t_y60 ? 0.0 : absorption_t_floor61 - 2.0 * floor(absorption_t_floor61 * 0.5)) < 0.5 ? absorption_t_mul119 : -absorption_t_mul119) : absorption_t_mul119;
}

highp float absorption_t_value(highp vec3 absorption_t_P, highp float ntime)
{
    highp vec3 absorption_t_vadd121 = absorption_t_P * 3.0 + vec3(0.2, 0.4, 0.37);
    highp vec3 absorption_t_vscale122 = absorption_t_vadd121 * 2.0;
    highp vec3 absorption_t_vscale123 = absorption_t_vadd121 * 4.0;
    highp float absorption_t_add124 = absorption_t_snoise5(absorption_t_vadd121.x, absorption_t_vadd121.y, absorption_t_vadd121.z, 0.0) + 0.5 * absorption_t_snoise5(absorption_t_vscale122.x, absorption_t_vscale122.y, absorption_t_vscale122.z, 1.0) + 0.25 * absorption_t_snoise5(absorption_t_vscale123.x, absorption_t_vscale123.y, absorption_t_vscale123.z, 2.0);
    highp vec3 absorption_t_vscale125 = absorption_t_vadd121 * 8.0;
    highp vec3 absorption_t_vscale126 = absorption_t_vadd121 * 16.0;
    highp vec3 absorption_t_vscale127 = absorption_t_vadd121 * 32.0;
    highp float absorption_t_add128 = absorption_t_add124 + 0.125 * absorption_t_snoise5(absorption_t_vscale125.x, absorption_t_vscale125.y, absorption_t_vscale125.z, 3.0) + 0.0625 * absorption_t_snoise5(absorption_t_vscale126.x, absorption_t_vscale126.y, absorption_t_vscale126.z, 4.0) + 0.03125 * absorption_t_snoise5(absorption_t_vscale127.x, absorption_t_vscale127.y, absorption_t_vscale127.z, 5.0);
    highp float absorption_t_v7 = 0.5 + 0.7 * absorption_t_add128;
    return absorption_t_v7;
}

highp vec3 absorption_t_color(highp vec3 absorption_t_P, highp float ntime)
{
    highp vec3 absorption_t_vadd130 = absorption_t_P * 3.0 + vec3(0.2, 0.4, 0.37);
    highp vec3 absorption_t_vscale131 = absorption_t_vadd130 * 2.0;
    highp vec3 absorption_t_vscale132 = absorption_t_vadd130 * 4.0;
    highp float absorption_t_add133 = absorption_t_snoise5(absorption_t_vadd130.x, absorption_t_vadd130.y, absorption_t_vadd130.z, 0.0) + 0.5 * absorption_t_snoise5(absorption_t_vscale131.x, absorption_t_vscale131.y, absorption_t_vscale131.z, 1.0) + 0.25 * absorption_t_snoise5(absorption_t_vscale132.x, absorption_t_vscale132.y, absorption_t_vscale132.z, 2.0);
    highp vec3 absorption_t_vscale134 = absorption_t_vadd130 * 8.0;
    highp vec3 absorption_t_vscale135 = absorption_t_vadd130 * 16.0;
    highp vec3 absorption_t_vscale136 = absorption_t_vadd130 * 32.0;
    highp float absorption_t_add137 = absorption_t_add133 + 0.125 * absorption_t_snoise5(absorption_t_vscale134.x, absorption_t_vscale134.y, absorption_t_vscale134.z, 3.0) + 0.0625 * absorption_t_snoise5(absorption_t_vscale135.x, absorption_t_vscale135.y, absorption_t_vscale135.z, 4.0) + 0.03125 * absorption_t_snoise5(absorption_t_vscale136.x, absorption_t_vscale136.y, absorption_t_vscale136.z, 5.0);
    highp float absorption_t_mul138 = 9.0 * min(max(0.5 + 0.7 * absorption_t_add137, 0.0), 1.0);
    highp float absorption_t_min139 = min(floor(absorption_t_mul138), 8.0);
    highp float absorption_t_clamp140 = min(max(ntime, 0.0), 1.0);
    highp float absorption_t_pow141 = absorption_t_pow6(absorption_t_clamp140, 4.0);
    highp vec3 absorption_t_vmix142 = vec3(0.1, 0.0, 0.3) * (1.0 - absorption_t_pow141) + vec3(0.02, 0.02, 0.05) * absorption_t_pow141;
    highp float absorption_t_pow143 = absorption_t_pow6(absorption_t_clamp140, 3.5);
    highp vec3 absorption_t_vmix144 = vec3(0.2, 0.1, 0.6) * (1.0 - absorption_t_pow143) + vec3(0.03, 0.03, 0.06) * absorption_t_pow143;
    highp float absorption_t_pow145 = absorption_t_pow6(absorption_t_clamp140, 3.0);
    highp vec3 absorption_t_vmix146 = vec3(0.1, 0.3, 0.8) * (1.0 - absorption_t_pow145) + vec3(0.04, 0.04, 0.07) * absorption_t_pow145;
    highp float absorption_t_pow147 = absorption_t_pow6(absorption_t_clamp140, 2.5);
    highp vec3 absorption_t_vmix148 = vec3(0.0, 0.6, 0.7) * (1.0 - absorption_t_pow147) + vec3(0.05, 0.05, 0.08) * absorption_t_pow147;
    highp float absorption_t_pow149 = absorption_t_pow6(absorption_t_clamp140, 2.0);
    highp vec3 absorption_t_vmix150 = vec3(0.1, 0.7, 0.3) * (1.0 - absorption_t_pow149) + vec3(0.06, 0.06, 0.09) * absorption_t_pow149;
    highp float absorption_t_pow151 = absorption_t_pow6(absorption_t_clamp140, 1.6);
    highp vec3 absorption_t_vmix152 = vec3(0.6, 0.8, 0.1) * (1.0 - absorption_t_pow151) + vec3(0.07, 0.07, 0.1) * absorption_t_pow151;
    highp float absorption_t_pow153 = absorption_t_pow6(absorption_t_clamp140, 1.3);
    highp vec3 absorption_t_vmix154 = vec3(0.9, 0.8, 0.1) * (1.0 - absorption_t_pow153) + vec3(0.08, 0.08, 0.11) * absorption_t_pow153;
    highp vec3 absorption_t_vmix155 = vec3(1.0, 0.5, 0.0) * (1.0 - absorption_t_clamp140) + vec3(0.09, 0.09, 0.12) * absorption_t_clamp140;
    highp vec3 absorption_t_vsellt156 = absorption_t_min139 < 4.0 ? (absorption_t_min139 < 2.0 ? absorption_t_vmix142 : (absorption_t_min139 < 3.0 ? absorption_t_vmix144 : absorption_t_vmix146)) : (absorption_t_min139 < 6.0 ? (absorption_t_min139 < 5.0 ? absorption_t_vmix148 : absorption_t_vmix150) : (absorption_t_min139 < 7.0 ? absorption_t_vmix152 : (absorption_t_min139 < 8.0 ? absorption_t_vmix154 : absorption_t_vmix155)));
    highp vec3 absorption_t_vscale157 = absorption_t_vsellt156 * (-0.5);
    highp float absorption_t_pow158 = absorption_t_pow6(absorption_t_clamp140, 0.7);
    highp vec3 absorption_t_vmix159 = vec3(0.9, 0.2, 0.1) * (1.0 - absorption_t_pow158) + vec3(0.1, 0.1, 0.13) * absorption_t_pow158;
    highp vec3 absorption_t_vsellt160 = absorption_t_min139 < 4.0 ? (absorption_t_min139 < 2.0 ? (absorption_t_min139 < 1.0 ? absorption_t_vmix142 : absorption_t_vmix144) : (absorption_t_min139 < 3.0 ? absorption_t_vmix146 : absorption_t_vmix148)) : (absorption_t_min139 < 6.0 ? (absorption_t_min139 < 5.0 ? absorption_t_vmix150 : absorption_t_vmix152) : (absorption_t_min139 < 7.0 ? absorption_t_vmix154 : (absorption_t_min139 < 8.0 ? absorption_t_vmix155 : absorption_t_vmix159)));
    highp float absorption_t_pow161 = absorption_t_pow6(absorption_t_clamp140, 0.5);
    highp vec3 absorption_t_vmix162 = vec3(0.7, 0.0, 0.2) * (1.0 - absorption_t_pow161) + vec3(0.11, 0.11, 0.14) * absorption_t_pow161;
    highp vec3 absorption_t_vsellt163 = absorption_t_min139 < 4.0 ? (absorption_t_min139 < 2.0 ? (absorption_t_min139 < 1.0 ? absorption_t_vmix144 : absorption_t_vmix146) : (absorption_t_min139 < 3.0 ? absorption_t_vmix148 : absorption_t_vmix150)) : (absorption_t_min139 < 6.0 ? (absorption_t_min139 < 5.0 ? absorption_t_vmix152 : absorption_t_vmix154) : (absorption_t_min139 < 7.0 ? absorption_t_vmix155 : (absorption_t_min139 < 8.0 ? absorption_t_vmix159 : absorption_t_vmix162)));
    highp vec3 absorption_t_vsellt164 = absorption_t_min139 < 4.0 ? (absorption_t_min139 < 2.0 ? (absorption_t_min139 < 1.0 ? absorption_t_vmix146 : absorption_t_vmix148) : (absorption_t_min139 < 3.0 ? absorption_t_vmix150 : absorption_t_vmix152)) : (absorption_t_min139 < 6.0 ? (absorption_t_min139 < 5.0 ? absorption_t_vmix154 : absorption_t_vmix155) : (absorption_t_min139 < 7.0 ? absorption_t_vmix159 : absorption_t_vmix162));
    highp float absorption_t_sub165 = absorption_t_mul138 - absorption_t_min139;
    highp vec3 absorption_t_vscale166 = ((absorption_t_vscale157 + absorption_t_vsellt160 * 1.5 + absorption_t_vsellt163 * (-1.5) + absorption_t_vsellt164 * 0.5) * absorption_t_sub165 + (absorption_t_vsellt156 + absorption_t_vsellt160 * (-2.5) + absorption_t_vsellt163 * 2.0 + absorption_t_vsellt164 * (-0.5))) * absorption_t_sub165;
    highp vec3 absorption_t_rgb8 = (absorption_t_vscale166 + (absorption_t_vscale157 + absorption_t_vsellt163 * 0.5)) * absorption_t_sub165 + absorption_t_vsellt160;
    return absorption_t_rgb8;
}

