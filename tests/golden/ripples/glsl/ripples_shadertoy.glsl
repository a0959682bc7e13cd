/* texanim Shadertoy form ta (exact mode: the reference noise): generated, do not edit.
 * Paste into Shadertoy's Image tab as it is. The scene's 64 x 64 view is
 * fitted to iResolution; frame i of 4 shows from iTime = i / 24 s and the
 * animation loops.
 * Colour is sRGB-encoded, as the 8-bit PNGs of texanim render. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float ta_perm0(highp float ta_v16)
{
    highp float ta_imod17 = ta_v16 - 289.0 * floor((ta_v16 + 0.5) / 289.0);
    highp float ta_mul18 = (34.0 * ta_imod17 + 10.0) * ta_imod17;
    return ta_mul18 - 289.0 * floor((ta_mul18 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float ta_fade1(highp float ta_t20)
{
    return ta_t20 * ta_t20 * ta_t20 * (ta_t20 * (ta_t20 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float ta_lerp2(highp float ta_t22, highp float ta_a23, highp float ta_b24)
{
    return ta_a23 + ta_t22 * (ta_b24 - ta_a23);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float ta_cell3(highp float ta_v26, highp float ta_sm27)
{
    highp float ta_add28 = floor(ta_v26) + ta_sm27;
    highp float ta_sub29 = ta_add28 - 289.0 * floor(ta_add28 * 0.0034602076124567475);
    highp float ta_sellt30 = ta_sub29 < 0.0 ? ta_sub29 + 289.0 : ta_sub29;
    return ta_sellt30 < 288.5 ? ta_sellt30 : ta_sellt30 - 289.0;
}

/* the w cell of v mod the period wp plus sw = seed mod wp */
highp float ta_cellw4(highp float ta_v32, highp float ta_sw33, highp float ta_wp34)
{
    highp float ta_add35 = floor(ta_v32) + ta_sw33;
    highp float ta_sub36 = ta_add35 - ta_wp34 * floor(ta_add35 * (1.0 / ta_wp34));
    highp float ta_sellt37 = ta_sub36 < 0.0 ? ta_sub36 + ta_wp34 : ta_sub36;
    return ta_sellt37 < ta_wp34 - 0.5 ? ta_sellt37 : ta_sellt37 - ta_wp34;
}

/* the 4-D gradient h mod 32 (zero on axis h mod 32 / 8, signs from bits 0, 1, 2) dotted with (x, y, z, w) */
highp float ta_gradw5(highp float ta_h39, highp float ta_x40, highp float ta_y41, highp float ta_z42, highp float ta_w43)
{
    highp float ta_imod44 = ta_h39 - 32.0 * floor((ta_h39 + 0.5) / 32.0);
    highp float ta_floor45 = floor(ta_imod44 * 0.125);
    highp float ta_sub46 = ta_imod44 - 8.0 * ta_floor45;
    highp float ta_sellt47 = ta_floor45 < 0.5 ? ta_y41 : ta_x40;
    highp float ta_floor48 = floor(ta_sub46 * 0.5);
    highp float ta_sellt49 = ta_floor45 < 1.5 ? ta_z42 : ta_y41;
    highp float ta_sellt50 = ta_floor45 < 2.5 ? ta_w43 : ta_z42;
    return (ta_sub46 - 2.0 * floor((ta_sub46 + 0.5) / 2.0) < 0.5 ? ta_sellt47 : -ta_sellt47) + (ta_floor48 - 2.0 * floor((ta_floor48 + 0.5) / 2.0) < 0.5 ? ta_sellt49 : -ta_sellt49) + (floor(ta_sub46 * 0.25) < 0.5 ? ta_sellt50 : -ta_sellt50);
}

/* signed 4-D reference noise 0.64 n in [-1,1], periodic in w with the integer period wp; sm the seed mod 289, sw the seed mod wp */
highp float ta_snoisew6(highp float ta_x52, highp float ta_y53, highp float ta_z54, highp float ta_w55, highp float ta_sm56, highp float ta_wp57, highp float ta_sw58)
{
    highp float ta_sub59 = ta_w55 - floor(ta_w55);
    highp float ta_sub60 = ta_z54 - floor(ta_z54);
    highp float ta_fade61 = ta_fade1(ta_sub60);
    highp float ta_sub62 = ta_y53 - floor(ta_y53);
    highp float ta_fade63 = ta_fade1(ta_sub62);
    highp float ta_sub64 = ta_x52 - floor(ta_x52);
    highp float ta_fade65 = ta_fade1(ta_sub64);
    highp float ta_cell66 = ta_cell3(ta_x52, ta_sm56);
    highp float ta_cell67 = ta_cell3(ta_y53, ta_sm56);
    highp float ta_add68 = ta_perm0(ta_cell66) + ta_cell67;
    highp float ta_cell69 = ta_cell3(ta_z54, ta_sm56);
    highp float ta_add70 = ta_perm0(ta_add68) + ta_cell69;
    highp float ta_perm71 = ta_perm0(ta_add70);
    highp float ta_cellw72 = ta_cellw4(ta_w55, ta_sw58, ta_wp57);
    highp float ta_add73 = ta_perm0(ta_cell66 + 1.0) + ta_cell67;
    highp float ta_add74 = ta_perm0(ta_add73) + ta_cell69;
    highp float ta_perm75 = ta_perm0(ta_add74);
    highp float ta_sub76 = ta_sub64 - 1.0;
    highp float ta_add77 = ta_perm0(ta_add68 + 1.0) + ta_cell69;
    highp float ta_perm78 = ta_perm0(ta_add77);
    highp float ta_sub79 = ta_sub62 - 1.0;
    highp float ta_add80 = ta_perm0(ta_add73 + 1.0) + ta_cell69;
    highp float ta_perm81 = ta_perm0(ta_add80);
    highp float ta_lerp82 = ta_lerp2(ta_fade63, ta_lerp2(ta_fade65, ta_gradw5(ta_perm0(ta_perm71 + ta_cellw72), ta_sub64, ta_sub62, ta_sub60, ta_sub59), ta_gradw5(ta_perm0(ta_perm75 + ta_cellw72), ta_sub76, ta_sub62, ta_sub60, ta_sub59)), ta_lerp2(ta_fade65, ta_gradw5(ta_perm0(ta_perm78 + ta_cellw72), ta_sub64, ta_sub79, ta_sub60, ta_sub59), ta_gradw5(ta_perm0(ta_perm81 + ta_cellw72), ta_sub76, ta_sub79, ta_sub60, ta_sub59)));
    highp float ta_perm83 = ta_perm0(ta_add70 + 1.0);
    highp float ta_sub84 = ta_sub60 - 1.0;
    highp float ta_perm85 = ta_perm0(ta_add74 + 1.0);
    highp float ta_perm86 = ta_perm0(ta_add77 + 1.0);
    highp float ta_perm87 = ta_perm0(ta_add80 + 1.0);
    highp float ta_lerp88 = ta_lerp2(ta_fade63, ta_lerp2(ta_fade65, ta_gradw5(ta_perm0(ta_perm83 + ta_cellw72), ta_sub64, ta_sub62, ta_sub84, ta_sub59), ta_gradw5(ta_perm0(ta_perm85 + ta_cellw72), ta_sub76, ta_sub62, ta_sub84, ta_sub59)), ta_lerp2(ta_fade65, ta_gradw5(ta_perm0(ta_perm86 + ta_cellw72), ta_sub64, ta_sub79, ta_sub84, ta_sub59), ta_gradw5(ta_perm0(ta_perm87 + ta_cellw72), ta_sub76, ta_sub79, ta_sub84, ta_sub59)));
    highp float ta_add89 = ta_cellw72 + 1.0;
    highp float ta_sellt90 = ta_add89 < ta_wp57 - 0.5 ? ta_add89 : 0.0;
    highp float ta_sub91 = ta_sub59 - 1.0;
    highp float ta_lerp92 = ta_lerp2(ta_fade63, ta_lerp2(ta_fade65, ta_gradw5(ta_perm0(ta_perm71 + ta_sellt90), ta_sub64, ta_sub62, ta_sub60, ta_sub91), ta_gradw5(ta_perm0(ta_perm75 + ta_sellt90), ta_sub76, ta_sub62, ta_sub60, ta_sub91)), ta_lerp2(ta_fade65, ta_gradw5(ta_perm0(ta_perm78 + ta_sellt90), ta_sub64, ta_sub79, ta_sub60, ta_sub91), ta_gradw5(ta_perm0(ta_perm81 + ta_sellt90), ta_sub76, ta_sub79, ta_sub60, ta_sub91)));
    highp float ta_lerp93 = ta_lerp2(ta_fade63, ta_lerp2(ta_fade65, ta_gradw5(ta_perm0(ta_perm83 + ta_sellt90), ta_sub64, ta_sub62, ta_sub84, ta_sub91), ta_gradw5(ta_perm0(ta_perm85 + ta_sellt90), ta_sub76, ta_sub62, ta_sub84, ta_sub91)), ta_lerp2(ta_fade65, ta_gradw5(ta_perm0(ta_perm86 + ta_sellt90), ta_sub64, ta_sub79, ta_sub84, ta_sub91), ta_gradw5(ta_perm0(ta_perm87 + ta_sellt90), ta_sub76, ta_sub79, ta_sub84, ta_sub91)));
    return 0.64 * ta_lerp2(ta_fade1(ta_sub59), ta_lerp2(ta_fade61, ta_lerp82, ta_lerp88), ta_lerp2(ta_fade61, ta_lerp92, ta_lerp93));
}

/* pow(x, y) = 2^(y log2 x): x = m 2^e exactly (m in [sqrt 1/2, sqrt 2]), y e in exact parts, log2 m by the atanh series, 2^w by a polynomial */
highp float ta_pow7(highp float ta_x95, highp float ta_y96)
{
    highp float ta_floor97 = floor(ta_y96);
    highp float ta_mul98 = floor(ta_y96 * 256.0 + 0.5) * 0.00390625;
    highp float ta_abs99 = abs(ta_x95);
    highp float ta_sellt100 = ta_abs99 < 1.8446744073709552e+19 ? ta_abs99 : ta_abs99 * 5.421010862427522e-20;
    highp float ta_sellt101 = ta_sellt100 < 4294967296.0 ? ta_sellt100 : ta_sellt100 * 2.3283064365386963e-10;
    highp float ta_sellt102 = ta_sellt101 < 65536.0 ? ta_sellt101 : ta_sellt101 * 1.52587890625e-05;
    highp float ta_sellt103 = ta_sellt102 < 256.0 ? ta_sellt102 : ta_sellt102 * 0.00390625;
    highp float ta_sellt104 = ta_sellt103 < 16.0 ? ta_sellt103 : ta_sellt103 * 0.0625;
    highp float ta_sellt105 = ta_sellt104 < 4.0 ? ta_sellt104 : ta_sellt104 * 0.25;
    highp float ta_sellt106 = ta_sellt105 < 2.0 ? ta_sellt105 : ta_sellt105 * 0.5;
    highp float ta_sellt107 = ta_sellt106 < 1.0842021724855044e-19 ? ta_sellt106 * 1.8446744073709552e+19 : ta_sellt106;
    highp float ta_sellt108 = ta_sellt107 < 1.0842021724855044e-19 ? ta_sellt107 * 1.8446744073709552e+19 : ta_sellt107;
    highp float ta_sellt109 = ta_sellt108 < 4.656612873077393e-10 ? ta_sellt108 * 4294967296.0 : ta_sellt108;
    highp float ta_sellt110 = ta_sellt109 < 3.0517578125e-05 ? ta_sellt109 * 65536.0 : ta_sellt109;
    highp float ta_sellt111 = ta_sellt110 < 0.0078125 ? ta_sellt110 * 256.0 : ta_sellt110;
    highp float ta_sellt112 = ta_sellt111 < 0.125 ? ta_sellt111 * 16.0 : ta_sellt111;
    highp float ta_sellt113 = ta_sellt112 < 0.5 ? ta_sellt112 * 4.0 : ta_sellt112;
    highp float ta_sellt114 = ta_sellt113 < 1.0 ? ta_sellt113 * 2.0 : ta_sellt113;
    highp float ta_sellt115 = ta_abs99 < 1.8446744073709552e+19 ? 0.0 : 64.0;
    highp float ta_sellt116 = ta_sellt100 < 4294967296.0 ? ta_sellt115 : ta_sellt115 + 32.0;
    highp float ta_sellt117 = ta_sellt101 < 65536.0 ? ta_sellt116 : ta_sellt116 + 16.0;
    highp float ta_sellt118 = ta_sellt102 < 256.0 ? ta_sellt117 : ta_sellt117 + 8.0;
    highp float ta_sellt119 = ta_sellt103 < 16.0 ? ta_sellt118 : ta_sellt118 + 4.0;
    highp float ta_sellt120 = ta_sellt104 < 4.0 ? ta_sellt119 : ta_sellt119 + 2.0;
    highp float ta_sellt121 = ta_sellt105 < 2.0 ? ta_sellt120 : ta_sellt120 + 1.0;
    highp float ta_sellt122 = ta_sellt106 < 1.0842021724855044e-19 ? ta_sellt121 - 64.0 : ta_sellt121;
    highp float ta_sellt123 = ta_sellt107 < 1.0842021724855044e-19 ? ta_sellt122 - 64.0 : ta_sellt122;
    highp float ta_sellt124 = ta_sellt108 < 4.656612873077393e-10 ? ta_sellt123 - 32.0 : ta_sellt123;
    highp float ta_sellt125 = ta_sellt109 < 3.0517578125e-05 ? ta_sellt124 - 16.0 : ta_sellt124;
    highp float ta_sellt126 = ta_sellt110 < 0.0078125 ? ta_sellt125 - 8.0 : ta_sellt125;
    highp float ta_sellt127 = ta_sellt111 < 0.125 ? ta_sellt126 - 4.0 : ta_sellt126;
    highp float ta_sellt128 = ta_sellt112 < 0.5 ? ta_sellt127 - 2.0 : ta_sellt127;
    highp float ta_sellt129 = ta_sellt113 < 1.0 ? ta_sellt128 - 1.0 : ta_sellt128;
    highp float ta_sellt130 = 0.0 < ta_abs99 ? (1.4142135381698608 < ta_sellt114 ? ta_sellt129 + 1.0 : ta_sellt129) : (-1000.0);
    highp float ta_mul131 = ta_mul98 * ta_sellt130;
    highp float ta_floor132 = floor(ta_mul131);
    highp float ta_sellt133 = 0.0 < ta_abs99 ? (1.4142135381698608 < ta_sellt114 ? ta_sellt114 * 0.5 : ta_sellt114) : 1.0;
    highp float ta_div134 = (ta_sellt133 - 1.0) / (ta_sellt133 + 1.0);
    highp float ta_mul135 = ta_div134 * ta_div134;
    highp float ta_mul136 = ta_y96 * ((ta_div134 + ta_div134 * ta_mul135 * (((0.1111111119389534 * ta_mul135 + 0.1428571492433548) * ta_mul135 + 0.20000000298023224) * ta_mul135 + 0.3333333432674408)) * 2.885390043258667);
    highp float ta_floor137 = floor(ta_mul136 + 0.5);
    highp float ta_add138 = ta_mul131 - ta_floor132 + (ta_y96 - ta_mul98) * ta_sellt130 + (ta_mul136 - ta_floor137);
    highp float ta_floor139 = floor(ta_add138 + 0.5);
    highp float ta_sub140 = ta_add138 - ta_floor139;
    highp float ta_min141 = min(max(ta_floor139 + ta_floor132 + ta_floor137, (-151.0)), 129.0);
    highp float ta_mul142 = (((((((1.5252733646775596e-05 * ta_sub140 + 0.0001540352968731895) * ta_sub140 + 0.0013333557872101665) * ta_sub140 + 0.009618128649890423) * ta_sub140 + 0.05550410971045494) * ta_sub140 + 0.24022650718688965) * ta_sub140 + 0.6931471824645996) * ta_sub140 + 1.0) * (127.0 < ta_min141 ? (128.0 < ta_min141 ? 4.0 : 2.0) : 1.0);
    highp float ta_min143 = min(ta_min141, 127.0);
    highp float ta_abs144 = abs(ta_min143);
    highp float ta_floor145 = floor(ta_abs144);
    highp float ta_floor146 = floor(ta_abs144 * 0.5);
    highp float ta_floor147 = floor(ta_abs144 * 0.25);
    highp float ta_mul148 = ta_mul142 * (ta_floor145 - 2.0 * floor(ta_floor145 * 0.5) < 0.5 ? 1.0 : (ta_min143 < 0.0 ? 0.5 : 2.0)) * (ta_floor146 - 2.0 * floor(ta_floor146 * 0.5) < 0.5 ? 1.0 : (ta_min143 < 0.0 ? 0.25 : 4.0)) * (ta_floor147 - 2.0 * floor(ta_floor147 * 0.5) < 0.5 ? 1.0 : (ta_min143 < 0.0 ? 0.0625 : 16.0));
    highp float ta_floor149 = floor(ta_abs144 * 0.125);
    highp float ta_floor150 = floor(ta_abs144 * 0.0625);
    highp float ta_floor151 = floor(ta_abs144 * 0.03125);
    highp float ta_mul152 = ta_mul148 * (ta_floor149 - 2.0 * floor(ta_floor149 * 0.5) < 0.5 ? 1.0 : (ta_min143 < 0.0 ? 0.00390625 : 256.0)) * (ta_floor150 - 2.0 * floor(ta_floor150 * 0.5) < 0.5 ? 1.0 : (ta_min143 < 0.0 ? 1.52587890625e-05 : 65536.0)) * (ta_floor151 - 2.0 * floor(ta_floor151 * 0.5) < 0.5 ? 1.0 : (ta_min143 < 0.0 ? 2.3283064365386963e-10 : 4294967296.0));
    highp float ta_floor153 = floor(ta_abs144 * 0.015625);
    highp float ta_floor154 = floor(ta_abs144 * 0.0078125);
    highp float ta_mul155 = ta_mul152 * (ta_floor153 - 2.0 * floor(ta_floor153 * 0.5) < 0.5 ? 1.0 : (ta_min143 < 0.0 ? 5.421010862427522e-20 : 1.8446744073709552e+19)) * (ta_floor154 - 2.0 * floor(ta_floor154 * 0.5) < 0.5 ? 1.0 : (ta_min143 < 0.0 ? 2.938735877055719e-39 : 1.0));
    return ta_x95 < 0.0 ? ((ta_floor97 < ta_y96 ? 0.0 : ta_floor97 - 2.0 * floor(ta_floor97 * 0.5)) < 0.5 ? ta_mul155 : -ta_mul155) : ta_mul155;
}

highp vec3 ta_color(highp vec3 ta_P, highp float ntime)
{
    highp vec3 ta_vscale157 = ta_P * 1.5;
    highp float ta_vx158 = ta_vscale157.x;
    highp float ta_vy159 = ta_vscale157.y;
    highp float ta_vz160 = ta_vscale157.z;
    highp float ta_mul161 = 2.0 * ntime;
    highp vec3 ta_vec162 = vec3(2.0 * (0.5 + 0.5 * ta_snoisew6(ta_vx158, ta_vy159, ta_vz160, ta_mul161, 0.0, 2.0, 0.0)) - 1.0, 2.0 * (0.5 + 0.5 * ta_snoisew6(ta_vx158, ta_vy159, ta_vz160, ta_mul161, 101.0, 2.0, 1.0)) - 1.0, 2.0 * (0.5 + 0.5 * ta_snoisew6(ta_vx158, ta_vy159, ta_vz160, ta_mul161, 203.0, 2.0, 1.0)) - 1.0);
    highp vec3 ta_vadd163 = (ta_P + ta_vec162 * 0.08) * 3.0 + vec3(0.0, 0.0, 0.37);
    highp float ta_mul164 = 3.0 * ntime;
    highp vec3 ta_vscale165 = ta_vadd163 * 2.0;
    highp float ta_div166 = 1.3 * (abs(ta_snoisew6(ta_vadd163.x, ta_vadd163.y, ta_vadd163.z, ta_mul164, 0.0, 3.0, 0.0)) + 0.5 * abs(ta_snoisew6(ta_vscale165.x, ta_vscale165.y, ta_vscale165.z, ta_mul164 * 2.0, 1.0, 3.0, 1.0))) / 0.6;
    highp float ta_mul167 = 2.0 * min(max(ta_pow7(min(max(min(max(ta_div166, 0.0), 1.0), 0.0), 1.0), 0.35), 0.0), 1.0);
    highp float ta_min168 = min(floor(ta_mul167), 1.0);
    highp vec3 ta_vsellt169 = ta_min168 < 1.0 ? vec3(0.9, 1.0, 1.0) : vec3(0.3, 0.7, 0.85);
    highp vec3 ta_vsellt170 = ta_min168 < 1.0 ? vec3(0.3, 0.7, 0.85) : vec3(0.02, 0.25, 0.45);
    highp float ta_sub171 = ta_mul167 - ta_min168;
    highp vec3 ta_vadd172 = ((vec3((-0.45), (-0.5), (-0.5)) + ta_vsellt169 * 1.5 + ta_vsellt170 * (-1.5) + vec3(0.01, 0.125, 0.225)) * ta_sub171 + (vec3(0.9, 1.0, 1.0) + ta_vsellt169 * (-2.5) + ta_vsellt170 * 2.0 + vec3((-0.01), (-0.125), (-0.225)))) * ta_sub171 + (vec3((-0.45), (-0.5), (-0.5)) + ta_vsellt170 * 0.5);
    highp vec3 ta_rgb9 = ta_vadd172 * ta_sub171 + ta_vsellt169;
    return ta_rgb9;
}

highp float ta_srgb15(highp float v)
{
    v = min(max(v, 0.0), 1.0);
    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    highp float ta_frame11 = floor(iTime * 24.0);
    highp float ntime = mod(ta_frame11, 4.0) / 4.0;
    highp float ta_scale12 = min(iResolution.x / 64.0, iResolution.y / 64.0);
    highp vec2 ta_px13 = (fragCoord - 0.5 * (iResolution.xy - ta_scale12 * vec2(64.0, 64.0))) / ta_scale12;
    bool ta_inside14 = ta_px13.x >= 0.0 && ta_px13.y >= 0.0 && ta_px13.x <= 64.0 && ta_px13.y <= 64.0;
    /* The reference camera: orthographic, down -z onto the plane z = 0;
     * the texture point is the pixel centre on the view window. */
    highp vec3 ta_w176 = vec3((-1.0) + ta_px13.x * 0.03125, (-1.0) + ta_px13.y * 0.03125, 0.0);
    highp vec3 ta_P174 = vec3(ta_w176.x, ta_w176.y, 0.0);
    highp vec3 ta_c175 = ta_color(ta_P174, ntime);
    highp vec3 ta_out10;
    ta_out10 = ta_c175;
    if (!ta_inside14)
        ta_out10 = vec3(0.0);
    fragColor = vec4(ta_srgb15(ta_out10.x), ta_srgb15(ta_out10.y), ta_srgb15(ta_out10.z), 1.0);
}
