#version 300 es
/* texanim fragment shader absorption_t (exact mode: the reference noise): generated, do not edit.
 * Draws the scene's view at 64 x 64 pixels (gl_FragCoord) in linear RGB,
 * as texanim render does; set the uniform ntime (frame i of 4: ntime = i / (N - 1)). */
precision highp float;
precision highp int;
#if defined(GL_ES) && !defined(GL_FRAGMENT_PRECISION_HIGH)
#error "texanim needs highp floats in fragment shaders"
#endif

uniform highp float ntime;
out highp vec4 absorption_t_frag;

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

highp vec3 absorption_t_color(highp vec3 absorption_t_P, highp float ntime)
{
    highp vec3 absorption_t_vadd121 = absorption_t_P * 3.0 + vec3(0.2, 0.4, 0.37);
    highp vec3 absorption_t_vscale122 = absorption_t_vadd121 * 2.0;
    highp vec3 absorption_t_vscale123 = absorption_t_vadd121 * 4.0;
    highp float absorption_t_add124 = absorption_t_snoise5(absorption_t_vadd121.x, absorption_t_vadd121.y, absorption_t_vadd121.z, 0.0) + 0.5 * absorption_t_snoise5(absorption_t_vscale122.x, absorption_t_vscale122.y, absorption_t_vscale122.z, 1.0) + 0.25 * absorption_t_snoise5(absorption_t_vscale123.x, absorption_t_vscale123.y, absorption_t_vscale123.z, 2.0);
    highp vec3 absorption_t_vscale125 = absorption_t_vadd121 * 8.0;
    highp vec3 absorption_t_vscale126 = absorption_t_vadd121 * 16.0;
    highp vec3 absorption_t_vscale127 = absorption_t_vadd121 * 32.0;
    highp float absorption_t_add128 = absorption_t_add124 + 0.125 * absorption_t_snoise5(absorption_t_vscale125.x, absorption_t_vscale125.y, absorption_t_vscale125.z, 3.0) + 0.0625 * absorption_t_snoise5(absorption_t_vscale126.x, absorption_t_vscale126.y, absorption_t_vscale126.z, 4.0) + 0.03125 * absorption_t_snoise5(absorption_t_vscale127.x, absorption_t_vscale127.y, absorption_t_vscale127.z, 5.0);
    highp float absorption_t_mul129 = 9.0 * min(max(0.5 + 0.7 * absorption_t_add128, 0.0), 1.0);
    highp float absorption_t_min130 = min(floor(absorption_t_mul129), 8.0);
    highp float absorption_t_clamp131 = min(max(ntime, 0.0), 1.0);
    highp float absorption_t_pow132 = absorption_t_pow6(absorption_t_clamp131, 4.0);
    highp vec3 absorption_t_vmix133 = vec3(0.1, 0.0, 0.3) * (1.0 - absorption_t_pow132) + vec3(0.02, 0.02, 0.05) * absorption_t_pow132;
    highp float absorption_t_pow134 = absorption_t_pow6(absorption_t_clamp131, 3.5);
    highp vec3 absorption_t_vmix135 = vec3(0.2, 0.1, 0.6) * (1.0 - absorption_t_pow134) + vec3(0.03, 0.03, 0.06) * absorption_t_pow134;
    highp float absorption_t_pow136 = absorption_t_pow6(absorption_t_clamp131, 3.0);
    highp vec3 absorption_t_vmix137 = vec3(0.1, 0.3, 0.8) * (1.0 - absorption_t_pow136) + vec3(0.04, 0.04, 0.07) * absorption_t_pow136;
    highp float absorption_t_pow138 = absorption_t_pow6(absorption_t_clamp131, 2.5);
    highp vec3 absorption_t_vmix139 = vec3(0.0, 0.6, 0.7) * (1.0 - absorption_t_pow138) + vec3(0.05, 0.05, 0.08) * absorption_t_pow138;
    highp float absorption_t_pow140 = absorption_t_pow6(absorption_t_clamp131, 2.0);
    highp vec3 absorption_t_vmix141 = vec3(0.1, 0.7, 0.3) * (1.0 - absorption_t_pow140) + vec3(0.06, 0.06, 0.09) * absorption_t_pow140;
    highp float absorption_t_pow142 = absorption_t_pow6(absorption_t_clamp131, 1.6);
    highp vec3 absorption_t_vmix143 = vec3(0.6, 0.8, 0.1) * (1.0 - absorption_t_pow142) + vec3(0.07, 0.07, 0.1) * absorption_t_pow142;
    highp float absorption_t_pow144 = absorption_t_pow6(absorption_t_clamp131, 1.3);
    highp vec3 absorption_t_vmix145 = vec3(0.9, 0.8, 0.1) * (1.0 - absorption_t_pow144) + vec3(0.08, 0.08, 0.11) * absorption_t_pow144;
    highp vec3 absorption_t_vmix146 = vec3(1.0, 0.5, 0.0) * (1.0 - absorption_t_clamp131) + vec3(0.09, 0.09, 0.12) * absorption_t_clamp131;
    highp vec3 absorption_t_vsellt147 = absorption_t_min130 < 4.0 ? (absorption_t_min130 < 2.0 ? absorption_t_vmix133 : (absorption_t_min130 < 3.0 ? absorption_t_vmix135 : absorption_t_vmix137)) : (absorption_t_min130 < 6.0 ? (absorption_t_min130 < 5.0 ? absorption_t_vmix139 : absorption_t_vmix141) : (absorption_t_min130 < 7.0 ? absorption_t_vmix143 : (absorption_t_min130 < 8.0 ? absorption_t_vmix145 : absorption_t_vmix146)));
    highp vec3 absorption_t_vscale148 = absorption_t_vsellt147 * (-0.5);
    highp float absorption_t_pow149 = absorption_t_pow6(absorption_t_clamp131, 0.7);
    highp vec3 absorption_t_vmix150 = vec3(0.9, 0.2, 0.1) * (1.0 - absorption_t_pow149) + vec3(0.1, 0.1, 0.13) * absorption_t_pow149;
    highp vec3 absorption_t_vsellt151 = absorption_t_min130 < 4.0 ? (absorption_t_min130 < 2.0 ? (absorption_t_min130 < 1.0 ? absorption_t_vmix133 : absorption_t_vmix135) : (absorption_t_min130 < 3.0 ? absorption_t_vmix137 : absorption_t_vmix139)) : (absorption_t_min130 < 6.0 ? (absorption_t_min130 < 5.0 ? absorption_t_vmix141 : absorption_t_vmix143) : (absorption_t_min130 < 7.0 ? absorption_t_vmix145 : (absorption_t_min130 < 8.0 ? absorption_t_vmix146 : absorption_t_vmix150)));
    highp float absorption_t_pow152 = absorption_t_pow6(absorption_t_clamp131, 0.5);
    highp vec3 absorption_t_vmix153 = vec3(0.7, 0.0, 0.2) * (1.0 - absorption_t_pow152) + vec3(0.11, 0.11, 0.14) * absorption_t_pow152;
    highp vec3 absorption_t_vsellt154 = absorption_t_min130 < 4.0 ? (absorption_t_min130 < 2.0 ? (absorption_t_min130 < 1.0 ? absorption_t_vmix135 : absorption_t_vmix137) : (absorption_t_min130 < 3.0 ? absorption_t_vmix139 : absorption_t_vmix141)) : (absorption_t_min130 < 6.0 ? (absorption_t_min130 < 5.0 ? absorption_t_vmix143 : absorption_t_vmix145) : (absorption_t_min130 < 7.0 ? absorption_t_vmix146 : (absorption_t_min130 < 8.0 ? absorption_t_vmix150 : absorption_t_vmix153)));
    highp vec3 absorption_t_vsellt155 = absorption_t_min130 < 4.0 ? (absorption_t_min130 < 2.0 ? (absorption_t_min130 < 1.0 ? absorption_t_vmix137 : absorption_t_vmix139) : (absorption_t_min130 < 3.0 ? absorption_t_vmix141 : absorption_t_vmix143)) : (absorption_t_min130 < 6.0 ? (absorption_t_min130 < 5.0 ? absorption_t_vmix145 : absorption_t_vmix146) : (absorption_t_min130 < 7.0 ? absorption_t_vmix150 : absorption_t_vmix153));
    highp float absorption_t_sub156 = absorption_t_mul129 - absorption_t_min130;
    highp vec3 absorption_t_vscale157 = ((absorption_t_vscale148 + absorption_t_vsellt151 * 1.5 + absorption_t_vsellt154 * (-1.5) + absorption_t_vsellt155 * 0.5) * absorption_t_sub156 + (absorption_t_vsellt147 + absorption_t_vsellt151 * (-2.5) + absorption_t_vsellt154 * 2.0 + absorption_t_vsellt155 * (-0.5))) * absorption_t_sub156;
    highp vec3 absorption_t_rgb8 = (absorption_t_vscale157 + (absorption_t_vscale148 + absorption_t_vsellt154 * 0.5)) * absorption_t_sub156 + absorption_t_vsellt151;
    return absorption_t_rgb8;
}

void main()
{
    /* The reference camera: orthographic, down -z onto the plane z = 0;
     * the texture point is the pixel centre on the view window. */
    highp vec3 absorption_t_w161 = vec3((-1.0) + gl_FragCoord.x * 0.03125, (-1.0) + gl_FragCoord.y * 0.03125, 0.0);
    highp vec3 absorption_t_P159 = vec3(absorption_t_w161.x, absorption_t_w161.y, 0.0);
    highp vec3 absorption_t_c160 = absorption_t_color(absorption_t_P159, ntime);
    highp vec3 absorption_t_out9;
    absorption_t_out9 = absorption_t_c160;
    absorption_t_frag = vec4(absorption_t_out9, 1.0);
}
