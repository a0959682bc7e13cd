/* texanim Shadertoy form ripples_t (exact mode: the reference noise): generated, do not edit.
 * Paste into Shadertoy's Image tab as it is. The scene's 64 x 64 view is
 * fitted to iResolution; frame i of 4 shows from iTime = i / 24 s and the
 * animation loops.
 * Colour is sRGB-encoded, as the 8-bit PNGs of texanim render. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float ripples_t_perm0(highp float ripples_t_v16)
{
    highp float ripples_t_imod17 = ripples_t_v16 - 289.0 * floor((ripples_t_v16 + 0.5) / 289.0);
    highp float ripples_t_mul18 = (34.0 * ripples_t_imod17 + 10.0) * ripples_t_imod17;
    return ripples_t_mul18 - 289.0 * floor((ripples_t_mul18 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float ripples_t_fade1(highp float ripples_t_t20)
{
    return ripples_t_t20 * ripples_t_t20 * ripples_t_t20 * (ripples_t_t20 * (ripples_t_t20 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float ripples_t_lerp2(highp float ripples_t_t22, highp float ripples_t_a23, highp float ripples_t_b24)
{
    return ripples_t_a23 + ripples_t_t22 * (ripples_t_b24 - ripples_t_a23);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float ripples_t_cell3(highp float ripples_t_v26, highp float ripples_t_sm27)
{
    highp float ripples_t_add28 = floor(ripples_t_v26) + ripples_t_sm27;
    highp float ripples_t_sub29 = ripples_t_add28 - 289.0 * floor(ripples_t_add28 * 0.0034602076124567475);
    highp float ripples_t_sellt30 = ripples_t_sub29 < 0.0 ? ripples_t_sub29 + 289.0 : ripples_t_sub29;
    return ripples_t_sellt30 < 288.5 ? ripples_t_sellt30 : ripples_t_sellt30 - 289.0;
}

/* the w cell of v mod the period wp plus sw = seed mod wp */
highp float ripples_t_cellw4(highp float ripples_t_v32, highp float ripples_t_sw33, highp float ripples_t_wp34)
{
    highp float ripples_t_add35 = floor(ripples_t_v32) + ripples_t_sw33;
    highp float ripples_t_sub36 = ripples_t_add35 - ripples_t_wp34 * floor(ripples_t_add35 * (1.0 / ripples_t_wp34));
    highp float ripples_t_sellt37 = ripples_t_sub36 < 0.0 ? ripples_t_sub36 + ripples_t_wp34 : ripples_t_sub36;
    return ripples_t_sellt37 < ripples_t_wp34 - 0.5 ? ripples_t_sellt37 : ripples_t_sellt37 - ripples_t_wp34;
}

/* the 4-D gradient h mod 32 (zero on axis h mod 32 / 8, signs from bits 0, 1, 2) dotted with (x, y, z, w) */
highp float ripples_t_gradw5(highp float ripples_t_h39, highp float ripples_t_x40, highp float ripples_t_y41, highp float ripples_t_z42, highp float ripples_t_w43)
{
    highp float ripples_t_imod44 = ripples_t_h39 - 32.0 * floor((ripples_t_h39 + 0.5) / 32.0);
    highp float ripples_t_floor45 = floor(ripples_t_imod44 * 0.125);
    highp float ripples_t_sub46 = ripples_t_imod44 - 8.0 * ripples_t_floor45;
    highp float ripples_t_sellt47 = ripples_t_floor45 < 0.5 ? ripples_t_y41 : ripples_t_x40;
    highp float ripples_t_floor48 = floor(ripples_t_sub46 * 0.5);
    highp float ripples_t_sellt49 = ripples_t_floor45 < 1.5 ? ripples_t_z42 : ripples_t_y41;
    highp float ripples_t_sellt50 = ripples_t_floor45 < 2.5 ? ripples_t_w43 : ripples_t_z42;
    return (ripples_t_sub46 - 2.0 * floor((ripples_t_sub46 + 0.5) / 2.0) < 0.5 ? ripples_t_sellt47 : -ripples_t_sellt47) + (ripples_t_floor48 - 2.0 * floor((ripples_t_floor48 + 0.5) / 2.0) < 0.5 ? ripples_t_sellt49 : -ripples_t_sellt49) + (floor(ripples_t_sub46 * 0.25) < 0.5 ? ripples_t_sellt50 : -ripples_t_sellt50);
}

/* signed 4-D reference noise 0.64 n in [-1,1], periodic in w with the integer period wp; sm the seed mod 289, sw the seed mod wp */
highp float ripples_t_snoisew6(highp float ripples_t_x52, highp float ripples_t_y53, highp float ripples_t_z54, highp float ripples_t_w55, highp float ripples_t_sm56, highp float ripples_t_wp57, highp float ripples_t_sw58)
{
    highp float ripples_t_sub59 = ripples_t_w55 - floor(ripples_t_w55);
    highp float ripples_t_sub60 = ripples_t_z54 - floor(ripples_t_z54);
    highp float ripples_t_fade61 = ripples_t_fade1(ripples_t_sub60);
    highp float ripples_t_sub62 = ripples_t_y53 - floor(ripples_t_y53);
    highp float ripples_t_fade63 = ripples_t_fade1(ripples_t_sub62);
    highp float ripples_t_sub64 = ripples_t_x52 - floor(ripples_t_x52);
    highp float ripples_t_fade65 = ripples_t_fade1(ripples_t_sub64);
    highp float ripples_t_cell66 = ripples_t_cell3(ripples_t_x52, ripples_t_sm56);
    highp float ripples_t_cell67 = ripples_t_cell3(ripples_t_y53, ripples_t_sm56);
    highp float ripples_t_add68 = ripples_t_perm0(ripples_t_cell66) + ripples_t_cell67;
    highp float ripples_t_cell69 = ripples_t_cell3(ripples_t_z54, ripples_t_sm56);
    highp float ripples_t_add70 = ripples_t_perm0(ripples_t_add68) + ripples_t_cell69;
    highp float ripples_t_perm71 = ripples_t_perm0(ripples_t_add70);
    highp float ripples_t_cellw72 = ripples_t_cellw4(ripples_t_w55, ripples_t_sw58, ripples_t_wp57);
    highp float ripples_t_add73 = ripples_t_perm0(ripples_t_cell66 + 1.0) + ripples_t_cell67;
    highp float ripples_t_add74 = ripples_t_perm0(ripples_t_add73) + ripples_t_cell69;
    highp float ripples_t_perm75 = ripples_t_perm0(ripples_t_add74);
    highp float ripples_t_sub76 = ripples_t_sub64 - 1.0;
    highp float ripples_t_add77 = ripples_t_perm0(ripples_t_add68 + 1.0) + ripples_t_cell69;
    highp float ripples_t_perm78 = ripples_t_perm0(ripples_t_add77);
    highp float ripples_t_sub79 = ripples_t_sub62 - 1.0;
    highp float ripples_t_add80 = ripples_t_perm0(ripples_t_add73 + 1.0) + ripples_t_cell69;
    highp float ripples_t_perm81 = ripples_t_perm0(ripples_t_add80);
    highp float ripples_t_lerp82 = ripples_t_lerp2(ripples_t_fade63, ripples_t_lerp2(ripples_t_fade65, ripples_t_gradw5(ripples_t_perm0(ripples_t_perm71 + ripples_t_cellw72), ripples_t_sub64, ripples_t_sub62, ripples_t_sub60, ripples_t_sub59), ripples_t_gradw5(ripples_t_perm0(ripples_t_perm75 + ripples_t_cellw72), ripples_t_sub76, ripples_t_sub62, ripples_t_sub60, ripples_t_sub59)), ripples_t_lerp2(ripples_t_fade65, ripples_t_gradw5(ripples_t_perm0(ripples_t_perm78 + ripples_t_cellw72), ripples_t_sub64, ripples_t_sub79, ripples_t_sub60, ripples_t_sub59), ripples_t_gradw5(ripples_t_perm0(ripples_t_perm81 + ripples_t_cellw72), ripples_t_sub76, ripples_t_sub79, ripples_t_sub60, ripples_t_sub59)));
    highp float ripples_t_perm83 = ripples_t_perm0(ripples_t_add70 + 1.0);
    highp float ripples_t_sub84 = ripples_t_sub60 - 1.0;
    highp float ripples_t_perm85 = ripples_t_perm0(ripples_t_add74 + 1.0);
    highp float ripples_t_perm86 = ripples_t_perm0(ripples_t_add77 + 1.0);
    highp float ripples_t_perm87 = ripples_t_perm0(ripples_t_add80 + 1.0);
    highp float ripples_t_lerp88 = ripples_t_lerp2(ripples_t_fade63, ripples_t_lerp2(ripples_t_fade65, ripples_t_gradw5(ripples_t_perm0(ripples_t_perm83 + ripples_t_cellw72), ripples_t_sub64, ripples_t_sub62, ripples_t_sub84, ripples_t_sub59), ripples_t_gradw5(ripples_t_perm0(ripples_t_perm85 + ripples_t_cellw72), ripples_t_sub76, ripples_t_sub62, ripples_t_sub84, ripples_t_sub59)), ripples_t_lerp2(ripples_t_fade65, ripples_t_gradw5(ripples_t_perm0(ripples_t_perm86 + ripples_t_cellw72), ripples_t_sub64, ripples_t_sub79, ripples_t_sub84, ripples_t_sub59), ripples_t_gradw5(ripples_t_perm0(ripples_t_perm87 + ripples_t_cellw72), ripples_t_sub76, ripples_t_sub79, ripples_t_sub84, ripples_t_sub59)));
    highp float ripples_t_add89 = ripples_t_cellw72 + 1.0;
    highp float ripples_t_sellt90 = ripples_t_add89 < ripples_t_wp57 - 0.5 ? ripples_t_add89 : 0.0;
    highp float ripples_t_sub91 = ripples_t_sub59 - 1.0;
    highp float ripples_t_lerp92 = ripples_t_lerp2(ripples_t_fade63, ripples_t_lerp2(ripples_t_fade65, ripples_t_gradw5(ripples_t_perm0(ripples_t_perm71 + ripples_t_sellt90), ripples_t_sub64, ripples_t_sub62, ripples_t_sub60, ripples_t_sub91), ripples_t_gradw5(ripples_t_perm0(ripples_t_perm75 + ripples_t_sellt90), ripples_t_sub76, ripples_t_sub62, ripples_t_sub60, ripples_t_sub91)), ripples_t_lerp2(ripples_t_fade65, ripples_t_gradw5(ripples_t_perm0(ripples_t_perm78 + ripples_t_sellt90), ripples_t_sub64, ripples_t_sub79, ripples_t_sub60, ripples_t_sub91), ripples_t_gradw5(ripples_t_perm0(ripples_t_perm81 + ripples_t_sellt90), ripples_t_sub76, ripples_t_sub79, ripples_t_sub60, ripples_t_sub91)));
    highp float ripples_t_lerp93 = ripples_t_lerp2(ripples_t_fade63, ripples_t_lerp2(ripples_t_fade65, ripples_t_gradw5(ripples_t_perm0(ripples_t_perm83 + ripples_t_sellt90), ripples_t_sub64, ripples_t_sub62, ripples_t_sub84, ripples_t_sub91), ripples_t_gradw5(ripples_t_perm0(ripples_t_perm85 + ripples_t_sellt90), ripples_t_sub76, ripples_t_sub62, ripples_t_sub84, ripples_t_sub91)), ripples_t_lerp2(ripples_t_fade65, ripples_t_gradw5(ripples_t_perm0(ripples_t_perm86 + ripples_t_sellt90), ripples_t_sub64, ripples_t_sub79, ripples_t_sub84, ripples_t_sub91), ripples_t_gradw5(ripples_t_perm0(ripples_t_perm87 + ripples_t_sellt90), ripples_t_sub76, ripples_t_sub79, ripples_t_sub84, ripples_t_sub91)));
    return 0.64 * ripples_t_lerp2(ripples_t_fade1(ripples_t_sub59), ripples_t_lerp2(ripples_t_fade61, ripples_t_lerp82, ripples_t_lerp88), ripples_t_lerp2(ripples_t_fade61, ripples_t_lerp92, ripples_t_lerp93));
}

/* pow(x, y) = 2^(y log2 x): x = m 2^e exactly (m in [sqrt 1/2, sqrt 2]), y e in exact parts, log2 m by the atanh series, 2^w by a polynomial */
highp float ripples_t_pow7(highp float ripples_t_x95, highp float ripples_t_y96)
{
    highp float ripples_t_floor97 = floor(ripples_t_y96);
    highp float ripples_t_mul98 = floor(ripples_t_y96 * 256.0 + 0.5) * 0.00390625;
    highp float ripples_t_abs99 = abs(ripples_t_x95);
    highp float ripples_t_sellt100 = ripples_t_abs99 < 1.8446744073709552e+19 ? ripples_t_abs99 : ripples_t_abs99 * 5.421010862427522e-20;
    highp float ripples_t_sellt101 = ripples_t_sellt100 < 4294967296.0 ? ripples_t_sellt100 : ripples_t_sellt100 * 2.3283064365386963e-10;
    highp float ripples_t_sellt102 = ripples_t_sellt101 < 65536.0 ? ripples_t_sellt101 : ripples_t_sellt101 * 1.52587890625e-05;
    highp float ripples_t_sellt103 = ripples_t_sellt102 < 256.0 ? ripples_t_sellt102 : ripples_t_sellt102 * 0.00390625;
    highp float ripples_t_sellt104 = ripples_t_sellt103 < 16.0 ? ripples_t_sellt103 : ripples_t_sellt103 * 0.0625;
    highp float ripples_t_sellt105 = ripples_t_sellt104 < 4.0 ? ripples_t_sellt104 : ripples_t_sellt104 * 0.25;
    highp float ripples_t_sellt106 = ripples_t_sellt105 < 2.0 ? ripples_t_sellt105 : ripples_t_sellt105 * 0.5;
    highp float ripples_t_sellt107 = ripples_t_sellt106 < 1.0842021724855044e-19 ? ripples_t_sellt106 * 1.8446744073709552e+19 : ripples_t_sellt106;
    highp float ripples_t_sellt108 = ripples_t_sellt107 < 1.0842021724855044e-19 ? ripples_t_sellt107 * 1.8446744073709552e+19 : ripples_t_sellt107;
    highp float ripples_t_sellt109 = ripples_t_sellt108 < 4.656612873077393e-10 ? ripples_t_sellt108 * 4294967296.0 : ripples_t_sellt108;
    highp float ripples_t_sellt110 = ripples_t_sellt109 < 3.0517578125e-05 ? ripples_t_sellt109 * 65536.0 : ripples_t_sellt109;
    highp float ripples_t_sellt111 = ripples_t_sellt110 < 0.0078125 ? ripples_t_sellt110 * 256.0 : ripples_t_sellt110;
    highp float ripples_t_sellt112 = ripples_t_sellt111 < 0.125 ? ripples_t_sellt111 * 16.0 : ripples_t_sellt111;
    highp float ripples_t_sellt113 = ripples_t_sellt112 < 0.5 ? ripples_t_sellt112 * 4.0 : ripples_t_sellt112;
    highp float ripples_t_sellt114 = ripples_t_sellt113 < 1.0 ? ripples_t_sellt113 * 2.0 : ripples_t_sellt113;
    highp float ripples_t_sellt115 = ripples_t_abs99 < 1.8446744073709552e+19 ? 0.0 : 64.0;
    highp float ripples_t_sellt116 = ripples_t_sellt100 < 4294967296.0 ? ripples_t_sellt115 : ripples_t_sellt115 + 32.0;
    highp float ripples_t_sellt117 = ripples_t_sellt101 < 65536.0 ? ripples_t_sellt116 : ripples_t_sellt116 + 16.0;
    highp float ripples_t_sellt118 = ripples_t_sellt102 < 256.0 ? ripples_t_sellt117 : ripples_t_sellt117 + 8.0;
    highp float ripples_t_sellt119 = ripples_t_sellt103 < 16.0 ? ripples_t_sellt118 : ripples_t_sellt118 + 4.0;
    highp float ripples_t_sellt120 = ripples_t_sellt104 < 4.0 ? ripples_t_sellt119 : ripples_t_sellt119 + 2.0;
    highp float ripples_t_sellt121 = ripples_t_sellt105 < 2.0 ? ripples_t_sellt120 : ripples_t_sellt120 + 1.0;
    highp float ripples_t_sellt122 = ripples_t_sellt106 < 1.0842021724855044e-19 ? ripples_t_sellt121 - 64.0 : ripples_t_sellt121;
    highp float ripples_t_sellt123 = ripples_t_sellt107 < 1.0842021724855044e-19 ? ripples_t_sellt122 - 64.0 : ripples_t_sellt122;
    highp float ripples_t_sellt124 = ripples_t_sellt108 < 4.656612873077393e-10 ? ripples_t_sellt123 - 32.0 : ripples_t_sellt123;
    highp float ripples_t_sellt125 = ripples_t_sellt109 < 3.0517578125e-05 ? ripples_t_sellt124 - 16.0 : ripples_t_sellt124;
    highp float ripples_t_sellt126 = ripples_t_sellt110 < 0.0078125 ? ripples_t_sellt125 - 8.0 : ripples_t_sellt125;
    highp float ripples_t_sellt127 = ripples_t_sellt111 < 0.125 ? ripples_t_sellt126 - 4.0 : ripples_t_sellt126;
    highp float ripples_t_sellt128 = ripples_t_sellt112 < 0.5 ? ripples_t_sellt127 - 2.0 : ripples_t_sellt127;
    highp float ripples_t_sellt129 = ripples_t_sellt113 < 1.0 ? ripples_t_sellt128 - 1.0 : ripples_t_sellt128;
    highp float ripples_t_sellt130 = 0.0 < ripples_t_abs99 ? (1.4142135381698608 < ripples_t_sellt114 ? ripples_t_sellt129 + 1.0 : ripples_t_sellt129) : (-1000.0);
    highp float ripples_t_mul131 = ripples_t_mul98 * ripples_t_sellt130;
    highp float ripples_t_floor132 = floor(ripples_t_mul131);
    highp float ripples_t_sellt133 = 0.0 < ripples_t_abs99 ? (1.4142135381698608 < ripples_t_sellt114 ? ripples_t_sellt114 * 0.5 : ripples_t_sellt114) : 1.0;
    highp float ripples_t_div134 = (ripples_t_sellt133 - 1.0) / (ripples_t_sellt133 + 1.0);
    highp float ripples_t_mul135 = ripples_t_div134 * ripples_t_div134;
    highp float ripples_t_mul136 = ripples_t_y96 * ((ripples_t_div134 + ripples_t_div134 * ripples_t_mul135 * (((0.1111111119389534 * ripples_t_mul135 + 0.1428571492433548) * ripples_t_mul135 + 0.20000000298023224) * ripples_t_mul135 + 0.3333333432674408)) * 2.885390043258667);
    highp float ripples_t_floor137 = floor(ripples_t_mul136 + 0.5);
    highp float ripples_t_add138 = ripples_t_mul131 - ripples_t_floor132 + (ripples_t_y96 - ripples_t_mul98) * ripples_t_sellt130 + (ripples_t_mul136 - ripples_t_floor137);
    highp float ripples_t_floor139 = floor(ripples_t_add138 + 0.5);
    highp float ripples_t_sub140 = ripples_t_add138 - ripples_t_floor139;
    highp float ripples_t_min141 = min(max(ripples_t_floor139 + ripples_t_floor132 + ripples_t_floor137, (-151.0)), 129.0);
    highp float ripples_t_mul142 = (((((((1.5252733646775596e-05 * ripples_t_sub140 + 0.0001540352968731895) * ripples_t_sub140 + 0.0013333557872101665) * ripples_t_sub140 + 0.009618128649890423) * ripples_t_sub140 + 0.05550410971045494) * ripples_t_sub140 + 0.24022650718688965) * ripples_t_sub140 + 0.6931471824645996) * ripples_t_sub140 + 1.0) * (127.0 < ripples_t_min141 ? (128.0 < ripples_t_min141 ? 4.0 : 2.0) : 1.0);
    highp float ripples_t_min143 = min(ripples_t_min141, 127.0);
    highp float ripples_t_abs144 = abs(ripples_t_min143);
    highp float ripples_t_floor145 = floor(ripples_t_abs144);
    highp float ripples_t_floor146 = floor(ripples_t_abs144 * 0.5);
    highp float ripples_t_floor147 = floor(ripples_t_abs144 * 0.25);
    highp float ripples_t_mul148 = ripples_t_mul142 * (ripples_t_floor145 - 2.0 * floor(ripples_t_floor145 * 0.5) < 0.5 ? 1.0 : (ripples_t_min143 < 0.0 ? 0.5 : 2.0)) * (ripples_t_floor146 - 2.0 * floor(ripples_t_floor146 * 0.5) < 0.5 ? 1.0 : (ripples_t_min143 < 0.0 ? 0.25 : 4.0)) * (ripples_t_floor147 - 2.0 * floor(ripples_t_floor147 * 0.5) < 0.5 ? 1.0 : (ripples_t_min143 < 0.0 ? 0.0625 : 16.0));
    highp float ripples_t_floor149 = floor(ripples_t_abs144 * 0.125);
    highp float ripples_t_floor150 = floor(ripples_t_abs144 * 0.0625);
    highp float ripples_t_floor151 = floor(ripples_t_abs144 * 0.03125);
    highp float ripples_t_mul152 = ripples_t_mul148 * (ripples_t_floor149 - 2.0 * floor(ripples_t_floor149 * 0.5) < 0.5 ? 1.0 : (ripples_t_min143 < 0.0 ? 0.00390625 : 256.0)) * (ripples_t_floor150 - 2.0 * floor(ripples_t_floor150 * 0.5) < 0.5 ? 1.0 : (ripples_t_min143 < 0.0 ? 1.52587890625e-05 : 65536.0)) * (ripples_t_floor151 - 2.0 * floor(ripples_t_floor151 * 0.5) < 0.5 ? 1.0 : (ripples_t_min143 < 0.0 ? 2.3283064365386963e-10 : 4294967296.0));
    highp float ripples_t_floor153 = floor(ripples_t_abs144 * 0.015625);
    highp float ripples_t_floor154 = floor(ripples_t_abs144 * 0.0078125);
    highp float ripples_t_mul155 = ripples_t_mul152 * (ripples_t_floor153 - 2.0 * floor(ripples_t_floor153 * 0.5) < 0.5 ? 1.0 : (ripples_t_min143 < 0.0 ? 5.421010862427522e-20 : 1.8446744073709552e+19)) * (ripples_t_floor154 - 2.0 * floor(ripples_t_floor154 * 0.5) < 0.5 ? 1.0 : (ripples_t_min143 < 0.0 ? 2.938735877055719e-39 : 1.0));
    return ripples_t_x95 < 0.0 ? ((ripples_t_floor97 < ripples_t_y96 ? 0.0 : ripples_t_floor97 - 2.0 * floor(ripples_t_floor97 * 0.5)) < 0.5 ? ripples_t_mul155 : -ripples_t_mul155) : ripples_t_mul155;
}

highp vec3 ripples_t_color(highp vec3 ripples_t_P, highp float ntime)
{
    highp vec3 ripples_t_vscale157 = ripples_t_P * 1.5;
    highp float ripples_t_vx158 = ripples_t_vscale157.x;
    highp float ripples_t_vy159 = ripples_t_vscale157.y;
    highp float ripples_t_vz160 = ripples_t_vscale157.z;
    highp float ripples_t_mul161 = 2.0 * ntime;
    highp vec3 ripples_t_vec162 = vec3(2.0 * (0.5 + 0.5 * ripples_t_snoisew6(ripples_t_vx158, ripples_t_vy159, ripples_t_vz160, ripples_t_mul161, 0.0, 2.0, 0.0)) - 1.0, 2.0 * (0.5 + 0.5 * ripples_t_snoisew6(ripples_t_vx158, ripples_t_vy159, ripples_t_vz160, ripples_t_mul161, 101.0, 2.0, 1.0)) - 1.0, 2.0 * (0.5 + 0.5 * ripples_t_snoisew6(ripples_t_vx158, ripples_t_vy159, ripples_t_vz160, ripples_t_mul161, 203.0, 2.0, 1.0)) - 1.0);
    highp vec3 ripples_t_vadd163 = (ripples_t_P + ripples_t_vec162 * 0.08) * 3.0 + vec3(0.0, 0.0, 0.37);
    highp float ripples_t_mul164 = 3.0 * ntime;
    highp vec3 ripples_t_vscale165 = ripples_t_vadd163 * 2.0;
    highp float ripples_t_div166 = 1.3 * (abs(ripples_t_snoisew6(ripples_t_vadd163.x, ripples_t_vadd163.y, ripples_t_vadd163.z, ripples_t_mul164, 0.0, 3.0, 0.0)) + 0.5 * abs(ripples_t_snoisew6(ripples_t_vscale165.x, ripples_t_vscale165.y, ripples_t_vscale165.z, ripples_t_mul164 * 2.0, 1.0, 3.0, 1.0))) / 0.6;
    highp float ripples_t_mul167 = 2.0 * min(max(ripples_t_pow7(min(max(min(max(ripples_t_div166, 0.0), 1.0), 0.0), 1.0), 0.35), 0.0), 1.0);
    highp float ripples_t_min168 = min(floor(ripples_t_mul167), 1.0);
    highp vec3 ripples_t_vsellt169 = ripples_t_min168 < 1.0 ? vec3(0.9, 1.0, 1.0) : vec3(0.3, 0.7, 0.85);
    highp vec3 ripples_t_vsellt170 = ripples_t_min168 < 1.0 ? vec3(0.3, 0.7, 0.85) : vec3(0.02, 0.25, 0.45);
    highp float ripples_t_sub171 = ripples_t_mul167 - ripples_t_min168;
    highp vec3 ripples_t_vadd172 = ((vec3((-0.45), (-0.5), (-0.5)) + ripples_t_vsellt169 * 1.5 + ripples_t_vsellt170 * (-1.5) + vec3(0.01, 0.125, 0.225)) * ripples_t_sub171 + (vec3(0.9, 1.0, 1.0) + ripples_t_vsellt169 * (-2.5) + ripples_t_vsellt170 * 2.0 + vec3((-0.01), (-0.125), (-0.225)))) * ripples_t_sub171 + (vec3((-0.45), (-0.5), (-0.5)) + ripples_t_vsellt170 * 0.5);
    highp vec3 ripples_t_rgb9 = ripples_t_vadd172 * ripples_t_sub171 + ripples_t_vsellt169;
    return ripples_t_rgb9;
}

highp float ripples_t_srgb15(highp float v)
{
    v = min(max(v, 0.0), 1.0);
    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    highp float ripples_t_frame11 = floor(iTime * 24.0);
    highp float ntime = mod(ripples_t_frame11, 4.0) / 4.0;
    highp float ripples_t_scale12 = min(iResolution.x / 64.0, iResolution.y / 64.0);
    highp vec2 ripples_t_px13 = (fragCoord - 0.5 * (iResolution.xy - ripples_t_scale12 * vec2(64.0, 64.0))) / ripples_t_scale12;
    bool ripples_t_inside14 = ripples_t_px13.x >= 0.0 && ripples_t_px13.y >= 0.0 && ripples_t_px13.x <= 64.0 && ripples_t_px13.y <= 64.0;
    /* The reference camera: orthographic, down -z onto the plane z = 0;
     * the texture point is the pixel centre on the view window. */
    highp vec3 ripples_t_w176 = vec3((-1.0) + ripples_t_px13.x * 0.03125, (-1.0) + ripples_t_px13.y * 0.03125, 0.0);
    highp vec3 ripples_t_P174 = vec3(ripples_t_w176.x, ripples_t_w176.y, 0.0);
    highp vec3 ripples_t_c175 = ripples_t_color(ripples_t_P174, ntime);
    highp vec3 ripples_t_out10;
    ripples_t_out10 = ripples_t_c175;
    if (!ripples_t_inside14)
        ripples_t_out10 = vec3(0.0);
    fragColor = vec4(ripples_t_srgb15(ripples_t_out10.x), ripples_t_srgb15(ripples_t_out10.y), ripples_t_srgb15(ripples_t_out10.z), 1.0);
}
