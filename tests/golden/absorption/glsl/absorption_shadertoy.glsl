/* texanim Shadertoy form absorption_t (exact mode: the reference noise): generated, do not edit.
 * Paste into Shadertoy's Image tab as it is. The scene's 64 x 64 view is
 * fitted to iResolution; frame i of 4 shows from iTime = i / 24 s, the last
 * one held after the end.
 * Colour is sRGB-encoded, as the 8-bit PNGs of texanim render. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float absorption_t_perm0(highp float absorption_t_v15)
{
    highp float absorption_t_imod16 = absorption_t_v15 - 289.0 * floor((absorption_t_v15 + 0.5) / 289.0);
    highp float absorption_t_mul17 = (34.0 * absorption_t_imod16 + 10.0) * absorption_t_imod16;
    return absorption_t_mul17 - 289.0 * floor((absorption_t_mul17 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float absorption_t_fade1(highp float absorption_t_t19)
{
    return absorption_t_t19 * absorption_t_t19 * absorption_t_t19 * (absorption_t_t19 * (absorption_t_t19 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float absorption_t_lerp2(highp float absorption_t_t21, highp float absorption_t_a22, highp float absorption_t_b23)
{
    return absorption_t_a22 + absorption_t_t21 * (absorption_t_b23 - absorption_t_a22);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float absorption_t_cell3(highp float absorption_t_v25, highp float absorption_t_sm26)
{
    highp float absorption_t_add27 = floor(absorption_t_v25) + absorption_t_sm26;
    highp float absorption_t_sub28 = absorption_t_add27 - 289.0 * floor(absorption_t_add27 * 0.0034602076124567475);
    highp float absorption_t_sellt29 = absorption_t_sub28 < 0.0 ? absorption_t_sub28 + 289.0 : absorption_t_sub28;
    return absorption_t_sellt29 < 288.5 ? absorption_t_sellt29 : absorption_t_sellt29 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
highp float absorption_t_grad4(highp float absorption_t_h31, highp float absorption_t_x32, highp float absorption_t_y33, highp float absorption_t_z34)
{
    highp float absorption_t_imod35 = absorption_t_h31 - 16.0 * floor((absorption_t_h31 + 0.5) / 16.0);
    highp float absorption_t_imod36 = absorption_t_imod35 - 2.0 * floor((absorption_t_imod35 + 0.5) / 2.0);
    highp float absorption_t_sellt37 = absorption_t_imod35 < 7.5 ? absorption_t_x32 : absorption_t_y33;
    highp float absorption_t_floor38 = floor(absorption_t_imod35 * 0.5);
    highp float absorption_t_sellt39 = absorption_t_imod35 < 3.5 ? absorption_t_y33 : (absorption_t_imod35 < 11.5 ? absorption_t_z34 : (absorption_t_imod36 < 0.5 ? absorption_t_x32 : absorption_t_z34));
    return (absorption_t_imod36 < 0.5 ? absorption_t_sellt37 : -absorption_t_sellt37) + (absorption_t_floor38 - 2.0 * floor((absorption_t_floor38 + 0.5) / 2.0) < 0.5 ? absorption_t_sellt39 : -absorption_t_sellt39);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
highp float absorption_t_snoise5(highp float absorption_t_x41, highp float absorption_t_y42, highp float absorption_t_z43, highp float absorption_t_sm44)
{
    highp float absorption_t_sub45 = absorption_t_z43 - floor(absorption_t_z43);
    highp float absorption_t_sub46 = absorption_t_y42 - floor(absorption_t_y42);
    highp float absorption_t_fade47 = absorption_t_fade1(absorption_t_sub46);
    highp float absorption_t_sub48 = absorption_t_x41 - floor(absorption_t_x41);
    highp float absorption_t_fade49 = absorption_t_fade1(absorption_t_sub48);
    highp float absorption_t_cell50 = absorption_t_cell3(absorption_t_x41, absorption_t_sm44);
    highp float absorption_t_cell51 = absorption_t_cell3(absorption_t_y42, absorption_t_sm44);
    highp float absorption_t_add52 = absorption_t_perm0(absorption_t_cell50) + absorption_t_cell51;
    highp float absorption_t_cell53 = absorption_t_cell3(absorption_t_z43, absorption_t_sm44);
    highp float absorption_t_add54 = absorption_t_perm0(absorption_t_add52) + absorption_t_cell53;
    highp float absorption_t_add55 = absorption_t_perm0(absorption_t_cell50 + 1.0) + absorption_t_cell51;
    highp float absorption_t_add56 = absorption_t_perm0(absorption_t_add55) + absorption_t_cell53;
    highp float absorption_t_sub57 = absorption_t_sub48 - 1.0;
    highp float absorption_t_add58 = absorption_t_perm0(absorption_t_add52 + 1.0) + absorption_t_cell53;
    highp float absorption_t_sub59 = absorption_t_sub46 - 1.0;
    highp float absorption_t_add60 = absorption_t_perm0(absorption_t_add55 + 1.0) + absorption_t_cell53;
    highp float absorption_t_sub61 = absorption_t_sub45 - 1.0;
    highp float absorption_t_lerp62 = absorption_t_lerp2(absorption_t_fade47, absorption_t_lerp2(absorption_t_fade49, absorption_t_grad4(absorption_t_perm0(absorption_t_add54 + 1.0), absorption_t_sub48, absorption_t_sub46, absorption_t_sub61), absorption_t_grad4(absorption_t_perm0(absorption_t_add56 + 1.0), absorption_t_sub57, absorption_t_sub46, absorption_t_sub61)), absorption_t_lerp2(absorption_t_fade49, absorption_t_grad4(absorption_t_perm0(absorption_t_add58 + 1.0), absorption_t_sub48, absorption_t_sub59, absorption_t_sub61), absorption_t_grad4(absorption_t_perm0(absorption_t_add60 + 1.0), absorption_t_sub57, absorption_t_sub59, absorption_t_sub61)));
    return 0.96 * absorption_t_lerp2(absorption_t_fade1(absorption_t_sub45), absorption_t_lerp2(absorption_t_fade47, absorption_t_lerp2(absorption_t_fade49, absorption_t_grad4(absorption_t_perm0(absorption_t_add54), absorption_t_sub48, absorption_t_sub46, absorption_t_sub45), absorption_t_grad4(absorption_t_perm0(absorption_t_add56), absorption_t_sub57, absorption_t_sub46, absorption_t_sub45)), absorption_t_lerp2(absorption_t_fade49, absorption_t_grad4(absorption_t_perm0(absorption_t_add58), absorption_t_sub48, absorption_t_sub59, absorption_t_sub45), absorption_t_grad4(absorption_t_perm0(absorption_t_add60), absorption_t_sub57, absorption_t_sub59, absorption_t_sub45))), absorption_t_lerp62);
}

/* pow(x, y) = 2^(y log2 x): x = m 2^e exactly (m in [sqrt 1/2, sqrt 2]), y e in exact parts, log2 m by the atanh series, 2^w by a polynomial */
highp float absorption_t_pow6(highp float absorption_t_x64, highp float absorption_t_y65)
{
    highp float absorption_t_floor66 = floor(absorption_t_y65);
    highp float absorption_t_mul67 = floor(absorption_t_y65 * 256.0 + 0.5) * 0.00390625;
    highp float absorption_t_abs68 = abs(absorption_t_x64);
    highp float absorption_t_sellt69 = absorption_t_abs68 < 1.8446744073709552e+19 ? absorption_t_abs68 : absorption_t_abs68 * 5.421010862427522e-20;
    highp float absorption_t_sellt70 = absorption_t_sellt69 < 4294967296.0 ? absorption_t_sellt69 : absorption_t_sellt69 * 2.3283064365386963e-10;
    highp float absorption_t_sellt71 = absorption_t_sellt70 < 65536.0 ? absorption_t_sellt70 : absorption_t_sellt70 * 1.52587890625e-05;
    highp float absorption_t_sellt72 = absorption_t_sellt71 < 256.0 ? absorption_t_sellt71 : absorption_t_sellt71 * 0.00390625;
    highp float absorption_t_sellt73 = absorption_t_sellt72 < 16.0 ? absorption_t_sellt72 : absorption_t_sellt72 * 0.0625;
    highp float absorption_t_sellt74 = absorption_t_sellt73 < 4.0 ? absorption_t_sellt73 : absorption_t_sellt73 * 0.25;
    highp float absorption_t_sellt75 = absorption_t_sellt74 < 2.0 ? absorption_t_sellt74 : absorption_t_sellt74 * 0.5;
    highp float absorption_t_sellt76 = absorption_t_sellt75 < 1.0842021724855044e-19 ? absorption_t_sellt75 * 1.8446744073709552e+19 : absorption_t_sellt75;
    highp float absorption_t_sellt77 = absorption_t_sellt76 < 1.0842021724855044e-19 ? absorption_t_sellt76 * 1.8446744073709552e+19 : absorption_t_sellt76;
    highp float absorption_t_sellt78 = absorption_t_sellt77 < 4.656612873077393e-10 ? absorption_t_sellt77 * 4294967296.0 : absorption_t_sellt77;
    highp float absorption_t_sellt79 = absorption_t_sellt78 < 3.0517578125e-05 ? absorption_t_sellt78 * 65536.0 : absorption_t_sellt78;
    highp float absorption_t_sellt80 = absorption_t_sellt79 < 0.0078125 ? absorption_t_sellt79 * 256.0 : absorption_t_sellt79;
    highp float absorption_t_sellt81 = absorption_t_sellt80 < 0.125 ? absorption_t_sellt80 * 16.0 : absorption_t_sellt80;
    highp float absorption_t_sellt82 = absorption_t_sellt81 < 0.5 ? absorption_t_sellt81 * 4.0 : absorption_t_sellt81;
    highp float absorption_t_sellt83 = absorption_t_sellt82 < 1.0 ? absorption_t_sellt82 * 2.0 : absorption_t_sellt82;
    highp float absorption_t_sellt84 = absorption_t_abs68 < 1.8446744073709552e+19 ? 0.0 : 64.0;
    highp float absorption_t_sellt85 = absorption_t_sellt69 < 4294967296.0 ? absorption_t_sellt84 : absorption_t_sellt84 + 32.0;
    highp float absorption_t_sellt86 = absorption_t_sellt70 < 65536.0 ? absorption_t_sellt85 : absorption_t_sellt85 + 16.0;
    highp float absorption_t_sellt87 = absorption_t_sellt71 < 256.0 ? absorption_t_sellt86 : absorption_t_sellt86 + 8.0;
    highp float absorption_t_sellt88 = absorption_t_sellt72 < 16.0 ? absorption_t_sellt87 : absorption_t_sellt87 + 4.0;
    highp float absorption_t_sellt89 = absorption_t_sellt73 < 4.0 ? absorption_t_sellt88 : absorption_t_sellt88 + 2.0;
    highp float absorption_t_sellt90 = absorption_t_sellt74 < 2.0 ? absorption_t_sellt89 : absorption_t_sellt89 + 1.0;
    highp float absorption_t_sellt91 = absorption_t_sellt75 < 1.0842021724855044e-19 ? absorption_t_sellt90 - 64.0 : absorption_t_sellt90;
    highp float absorption_t_sellt92 = absorption_t_sellt76 < 1.0842021724855044e-19 ? absorption_t_sellt91 - 64.0 : absorption_t_sellt91;
    highp float absorption_t_sellt93 = absorption_t_sellt77 < 4.656612873077393e-10 ? absorption_t_sellt92 - 32.0 : absorption_t_sellt92;
    highp float absorption_t_sellt94 = absorption_t_sellt78 < 3.0517578125e-05 ? absorption_t_sellt93 - 16.0 : absorption_t_sellt93;
    highp float absorption_t_sellt95 = absorption_t_sellt79 < 0.0078125 ? absorption_t_sellt94 - 8.0 : absorption_t_sellt94;
    highp float absorption_t_sellt96 = absorption_t_sellt80 < 0.125 ? absorption_t_sellt95 - 4.0 : absorption_t_sellt95;
    highp float absorption_t_sellt97 = absorption_t_sellt81 < 0.5 ? absorption_t_sellt96 - 2.0 : absorption_t_sellt96;
    highp float absorption_t_sellt98 = absorption_t_sellt82 < 1.0 ? absorption_t_sellt97 - 1.0 : absorption_t_sellt97;
    highp float absorption_t_sellt99 = 0.0 < absorption_t_abs68 ? (1.4142135381698608 < absorption_t_sellt83 ? absorption_t_sellt98 + 1.0 : absorption_t_sellt98) : (-1000.0);
    highp float absorption_t_mul100 = absorption_t_mul67 * absorption_t_sellt99;
    highp float absorption_t_floor101 = floor(absorption_t_mul100);
    highp float absorption_t_sellt102 = 0.0 < absorption_t_abs68 ? (1.4142135381698608 < absorption_t_sellt83 ? absorption_t_sellt83 * 0.5 : absorption_t_sellt83) : 1.0;
    highp float absorption_t_div103 = (absorption_t_sellt102 - 1.0) / (absorption_t_sellt102 + 1.0);
    highp float absorption_t_mul104 = absorption_t_div103 * absorption_t_div103;
    highp float absorption_t_mul105 = absorption_t_y65 * ((absorption_t_div103 + absorption_t_div103 * absorption_t_mul104 * (((0.1111111119389534 * absorption_t_mul104 + 0.1428571492433548) * absorption_t_mul104 + 0.20000000298023224) * absorption_t_mul104 + 0.3333333432674408)) * 2.885390043258667);
    highp float absorption_t_floor106 = floor(absorption_t_mul105 + 0.5);
    highp float absorption_t_add107 = absorption_t_mul100 - absorption_t_floor101 + (absorption_t_y65 - absorption_t_mul67) * absorption_t_sellt99 + (absorption_t_mul105 - absorption_t_floor106);
    highp float absorption_t_floor108 = floor(absorption_t_add107 + 0.5);
    highp float absorption_t_sub109 = absorption_t_add107 - absorption_t_floor108;
    highp float absorption_t_min110 = min(max(absorption_t_floor108 + absorption_t_floor101 + absorption_t_floor106, (-151.0)), 129.0);
    highp float absorption_t_mul111 = (((((((1.5252733646775596e-05 * absorption_t_sub109 + 0.0001540352968731895) * absorption_t_sub109 + 0.0013333557872101665) * absorption_t_sub109 + 0.009618128649890423) * absorption_t_sub109 + 0.05550410971045494) * absorption_t_sub109 + 0.24022650718688965) * absorption_t_sub109 + 0.6931471824645996) * absorption_t_sub109 + 1.0) * (127.0 < absorption_t_min110 ? (128.0 < absorption_t_min110 ? 4.0 : 2.0) : 1.0);
    highp float absorption_t_min112 = min(absorption_t_min110, 127.0);
    highp float absorption_t_abs113 = abs(absorption_t_min112);
    highp float absorption_t_floor114 = floor(absorption_t_abs113);
    highp float absorption_t_floor115 = floor(absorption_t_abs113 * 0.5);
    highp float absorption_t_floor116 = floor(absorption_t_abs113 * 0.25);
    highp float absorption_t_mul117 = absorption_t_mul111 * (absorption_t_floor114 - 2.0 * floor(absorption_t_floor114 * 0.5) < 0.5 ? 1.0 : (absorption_t_min112 < 0.0 ? 0.5 : 2.0)) * (absorption_t_floor115 - 2.0 * floor(absorption_t_floor115 * 0.5) < 0.5 ? 1.0 : (absorption_t_min112 < 0.0 ? 0.25 : 4.0)) * (absorption_t_floor116 - 2.0 * floor(absorption_t_floor116 * 0.5) < 0.5 ? 1.0 : (absorption_t_min112 < 0.0 ? 0.0625 : 16.0));
    highp float absorption_t_floor118 = floor(absorption_t_abs113 * 0.125);
    highp float absorption_t_floor119 = floor(absorption_t_abs113 * 0.0625);
    highp float absorption_t_floor120 = floor(absorption_t_abs113 * 0.03125);
    highp float absorption_t_mul121 = absorption_t_mul117 * (absorption_t_floor118 - 2.0 * floor(absorption_t_floor118 * 0.5) < 0.5 ? 1.0 : (absorption_t_min112 < 0.0 ? 0.00390625 : 256.0)) * (absorption_t_floor119 - 2.0 * floor(absorption_t_floor119 * 0.5) < 0.5 ? 1.0 : (absorption_t_min112 < 0.0 ? 1.52587890625e-05 : 65536.0)) * (absorption_t_floor120 - 2.0 * floor(absorption_t_floor120 * 0.5) < 0.5 ? 1.0 : (absorption_t_min112 < 0.0 ? 2.3283064365386963e-10 : 4294967296.0));
    highp float absorption_t_floor122 = floor(absorption_t_abs113 * 0.015625);
    highp float absorption_t_floor123 = floor(absorption_t_abs113 * 0.0078125);
    highp float absorption_t_mul124 = absorption_t_mul121 * (absorption_t_floor122 - 2.0 * floor(absorption_t_floor122 * 0.5) < 0.5 ? 1.0 : (absorption_t_min112 < 0.0 ? 5.421010862427522e-20 : 1.8446744073709552e+19)) * (absorption_t_floor123 - 2.0 * floor(absorption_t_floor123 * 0.5) < 0.5 ? 1.0 : (absorption_t_min112 < 0.0 ? 2.938735877055719e-39 : 1.0));
    return absorption_t_x64 < 0.0 ? ((absorption_t_floor66 < absorption_t_y65 ? 0.0 : absorption_t_floor66 - 2.0 * floor(absorption_t_floor66 * 0.5)) < 0.5 ? absorption_t_mul124 : -absorption_t_mul124) : absorption_t_mul124;
}

highp vec3 absorption_t_color(highp vec3 absorption_t_P, highp float ntime)
{
    highp vec3 absorption_t_vadd126 = absorption_t_P * 3.0 + vec3(0.2, 0.4, 0.37);
    highp vec3 absorption_t_vscale127 = absorption_t_vadd126 * 2.0;
    highp vec3 absorption_t_vscale128 = absorption_t_vadd126 * 4.0;
    highp float absorption_t_add129 = absorption_t_snoise5(absorption_t_vadd126.x, absorption_t_vadd126.y, absorption_t_vadd126.z, 0.0) + 0.5 * absorption_t_snoise5(absorption_t_vscale127.x, absorption_t_vscale127.y, absorption_t_vscale127.z, 1.0) + 0.25 * absorption_t_snoise5(absorption_t_vscale128.x, absorption_t_vscale128.y, absorption_t_vscale128.z, 2.0);
    highp vec3 absorption_t_vscale130 = absorption_t_vadd126 * 8.0;
    highp vec3 absorption_t_vscale131 = absorption_t_vadd126 * 16.0;
    highp vec3 absorption_t_vscale132 = absorption_t_vadd126 * 32.0;
    highp float absorption_t_add133 = absorption_t_add129 + 0.125 * absorption_t_snoise5(absorption_t_vscale130.x, absorption_t_vscale130.y, absorption_t_vscale130.z, 3.0) + 0.0625 * absorption_t_snoise5(absorption_t_vscale131.x, absorption_t_vscale131.y, absorption_t_vscale131.z, 4.0) + 0.03125 * absorption_t_snoise5(absorption_t_vscale132.x, absorption_t_vscale132.y, absorption_t_vscale132.z, 5.0);
    highp float absorption_t_mul134 = 9.0 * min(max(0.5 + 0.7 * absorption_t_add133, 0.0), 1.0);
    highp float absorption_t_min135 = min(floor(absorption_t_mul134), 8.0);
    highp float absorption_t_clamp136 = min(max(ntime, 0.0), 1.0);
    highp float absorption_t_pow137 = absorption_t_pow6(absorption_t_clamp136, 4.0);
    highp vec3 absorption_t_vmix138 = vec3(0.1, 0.0, 0.3) * (1.0 - absorption_t_pow137) + vec3(0.02, 0.02, 0.05) * absorption_t_pow137;
    highp float absorption_t_pow139 = absorption_t_pow6(absorption_t_clamp136, 3.5);
    highp vec3 absorption_t_vmix140 = vec3(0.2, 0.1, 0.6) * (1.0 - absorption_t_pow139) + vec3(0.03, 0.03, 0.06) * absorption_t_pow139;
    highp float absorption_t_pow141 = absorption_t_pow6(absorption_t_clamp136, 3.0);
    highp vec3 absorption_t_vmix142 = vec3(0.1, 0.3, 0.8) * (1.0 - absorption_t_pow141) + vec3(0.04, 0.04, 0.07) * absorption_t_pow141;
    highp float absorption_t_pow143 = absorption_t_pow6(absorption_t_clamp136, 2.5);
    highp vec3 absorption_t_vmix144 = vec3(0.0, 0.6, 0.7) * (1.0 - absorption_t_pow143) + vec3(0.05, 0.05, 0.08) * absorption_t_pow143;
    highp float absorption_t_pow145 = absorption_t_pow6(absorption_t_clamp136, 2.0);
    highp vec3 absorption_t_vmix146 = vec3(0.1, 0.7, 0.3) * (1.0 - absorption_t_pow145) + vec3(0.06, 0.06, 0.09) * absorption_t_pow145;
    highp float absorption_t_pow147 = absorption_t_pow6(absorption_t_clamp136, 1.6);
    highp vec3 absorption_t_vmix148 = vec3(0.6, 0.8, 0.1) * (1.0 - absorption_t_pow147) + vec3(0.07, 0.07, 0.1) * absorption_t_pow147;
    highp float absorption_t_pow149 = absorption_t_pow6(absorption_t_clamp136, 1.3);
    highp vec3 absorption_t_vmix150 = vec3(0.9, 0.8, 0.1) * (1.0 - absorption_t_pow149) + vec3(0.08, 0.08, 0.11) * absorption_t_pow149;
    highp vec3 absorption_t_vmix151 = vec3(1.0, 0.5, 0.0) * (1.0 - absorption_t_clamp136) + vec3(0.09, 0.09, 0.12) * absorption_t_clamp136;
    highp vec3 absorption_t_vsellt152 = absorption_t_min135 < 4.0 ? (absorption_t_min135 < 2.0 ? absorption_t_vmix138 : (absorption_t_min135 < 3.0 ? absorption_t_vmix140 : absorption_t_vmix142)) : (absorption_t_min135 < 6.0 ? (absorption_t_min135 < 5.0 ? absorption_t_vmix144 : absorption_t_vmix146) : (absorption_t_min135 < 7.0 ? absorption_t_vmix148 : (absorption_t_min135 < 8.0 ? absorption_t_vmix150 : absorption_t_vmix151)));
    highp vec3 absorption_t_vscale153 = absorption_t_vsellt152 * (-0.5);
    highp float absorption_t_pow154 = absorption_t_pow6(absorption_t_clamp136, 0.7);
    highp vec3 absorption_t_vmix155 = vec3(0.9, 0.2, 0.1) * (1.0 - absorption_t_pow154) + vec3(0.1, 0.1, 0.13) * absorption_t_pow154;
    highp vec3 absorption_t_vsellt156 = absorption_t_min135 < 4.0 ? (absorption_t_min135 < 2.0 ? (absorption_t_min135 < 1.0 ? absorption_t_vmix138 : absorption_t_vmix140) : (absorption_t_min135 < 3.0 ? absorption_t_vmix142 : absorption_t_vmix144)) : (absorption_t_min135 < 6.0 ? (absorption_t_min135 < 5.0 ? absorption_t_vmix146 : absorption_t_vmix148) : (absorption_t_min135 < 7.0 ? absorption_t_vmix150 : (absorption_t_min135 < 8.0 ? absorption_t_vmix151 : absorption_t_vmix155)));
    highp float absorption_t_pow157 = absorption_t_pow6(absorption_t_clamp136, 0.5);
    highp vec3 absorption_t_vmix158 = vec3(0.7, 0.0, 0.2) * (1.0 - absorption_t_pow157) + vec3(0.11, 0.11, 0.14) * absorption_t_pow157;
    highp vec3 absorption_t_vsellt159 = absorption_t_min135 < 4.0 ? (absorption_t_min135 < 2.0 ? (absorption_t_min135 < 1.0 ? absorption_t_vmix140 : absorption_t_vmix142) : (absorption_t_min135 < 3.0 ? absorption_t_vmix144 : absorption_t_vmix146)) : (absorption_t_min135 < 6.0 ? (absorption_t_min135 < 5.0 ? absorption_t_vmix148 : absorption_t_vmix150) : (absorption_t_min135 < 7.0 ? absorption_t_vmix151 : (absorption_t_min135 < 8.0 ? absorption_t_vmix155 : absorption_t_vmix158)));
    highp vec3 absorption_t_vsellt160 = absorption_t_min135 < 4.0 ? (absorption_t_min135 < 2.0 ? (absorption_t_min135 < 1.0 ? absorption_t_vmix142 : absorption_t_vmix144) : (absorption_t_min135 < 3.0 ? absorption_t_vmix146 : absorption_t_vmix148)) : (absorption_t_min135 < 6.0 ? (absorption_t_min135 < 5.0 ? absorption_t_vmix150 : absorption_t_vmix151) : (absorption_t_min135 < 7.0 ? absorption_t_vmix155 : absorption_t_vmix158));
    highp float absorption_t_sub161 = absorption_t_mul134 - absorption_t_min135;
    highp vec3 absorption_t_vscale162 = ((absorption_t_vscale153 + absorption_t_vsellt156 * 1.5 + absorption_t_vsellt159 * (-1.5) + absorption_t_vsellt160 * 0.5) * absorption_t_sub161 + (absorption_t_vsellt152 + absorption_t_vsellt156 * (-2.5) + absorption_t_vsellt159 * 2.0 + absorption_t_vsellt160 * (-0.5))) * absorption_t_sub161;
    highp vec3 absorption_t_rgb8 = (absorption_t_vscale162 + (absorption_t_vscale153 + absorption_t_vsellt159 * 0.5)) * absorption_t_sub161 + absorption_t_vsellt156;
    return absorption_t_rgb8;
}

highp float absorption_t_srgb14(highp float v)
{
    v = min(max(v, 0.0), 1.0);
    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    highp float absorption_t_frame10 = floor(iTime * 24.0);
    highp float ntime = min(max(absorption_t_frame10, 0.0), 3.0) / 3.0;
    highp float absorption_t_scale11 = min(iResolution.x / 64.0, iResolution.y / 64.0);
    highp vec2 absorption_t_px12 = (fragCoord - 0.5 * (iResolution.xy - absorption_t_scale11 * vec2(64.0, 64.0))) / absorption_t_scale11;
    bool absorption_t_inside13 = absorption_t_px12.x >= 0.0 && absorption_t_px12.y >= 0.0 && absorption_t_px12.x <= 64.0 && absorption_t_px12.y <= 64.0;
    /* The reference camera: orthographic, down -z onto the plane z = 0;
     * the texture point is the pixel centre on the view window. */
    highp vec3 absorption_t_w166 = vec3((-1.0) + absorption_t_px12.x * 0.03125, (-1.0) + absorption_t_px12.y * 0.03125, 0.0);
    highp vec3 absorption_t_P164 = vec3(absorption_t_w166.x, absorption_t_w166.y, 0.0);
    highp vec3 absorption_t_c165 = absorption_t_color(absorption_t_P164, ntime);
    highp vec3 absorption_t_out9;
    absorption_t_out9 = absorption_t_c165;
    if (!absorption_t_inside13)
        absorption_t_out9 = vec3(0.0);
    fragColor = vec4(absorption_t_srgb14(absorption_t_out9.x), absorption_t_srgb14(absorption_t_out9.y), absorption_t_srgb14(absorption_t_out9.z), 1.0);
}
