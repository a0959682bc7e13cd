/* texanim Shadertoy form ta (exact mode: the reference noise): generated, do not edit.
 * Paste into Shadertoy's Image tab as it is. The scene's 64 x 64 view is
 * fitted to iResolution; frame i of 4 shows from iTime = i / 24 s, the last
 * one held after the end.
 * Colour is sRGB-encoded, as the 8-bit PNGs of texanim render. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float ta_perm0(highp float ta_v15)
{
    highp float ta_imod16 = ta_v15 - 289.0 * floor((ta_v15 + 0.5) / 289.0);
    highp float ta_mul17 = (34.0 * ta_imod16 + 10.0) * ta_imod16;
    return ta_mul17 - 289.0 * floor((ta_mul17 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float ta_fade1(highp float ta_t19)
{
    return ta_t19 * ta_t19 * ta_t19 * (ta_t19 * (ta_t19 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float ta_lerp2(highp float ta_t21, highp float ta_a22, highp float ta_b23)
{
    return ta_a22 + ta_t21 * (ta_b23 - ta_a22);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float ta_cell3(highp float ta_v25, highp float ta_sm26)
{
    highp float ta_add27 = floor(ta_v25) + ta_sm26;
    highp float ta_sub28 = ta_add27 - 289.0 * floor(ta_add27 * 0.0034602076124567475);
    highp float ta_sellt29 = ta_sub28 < 0.0 ? ta_sub28 + 289.0 : ta_sub28;
    return ta_sellt29 < 288.5 ? ta_sellt29 : ta_sellt29 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
highp float ta_grad4(highp float ta_h31, highp float ta_x32, highp float ta_y33, highp float ta_z34)
{
    highp float ta_imod35 = ta_h31 - 16.0 * floor((ta_h31 + 0.5) / 16.0);
    highp float ta_imod36 = ta_imod35 - 2.0 * floor((ta_imod35 + 0.5) / 2.0);
    highp float ta_sellt37 = ta_imod35 < 7.5 ? ta_x32 : ta_y33;
    highp float ta_floor38 = floor(ta_imod35 * 0.5);
    highp float ta_sellt39 = ta_imod35 < 3.5 ? ta_y33 : (ta_imod35 < 11.5 ? ta_z34 : (ta_imod36 < 0.5 ? ta_x32 : ta_z34));
    return (ta_imod36 < 0.5 ? ta_sellt37 : -ta_sellt37) + (ta_floor38 - 2.0 * floor((ta_floor38 + 0.5) / 2.0) < 0.5 ? ta_sellt39 : -ta_sellt39);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
highp float ta_snoise5(highp float ta_x41, highp float ta_y42, highp float ta_z43, highp float ta_sm44)
{
    highp float ta_sub45 = ta_z43 - floor(ta_z43);
    highp float ta_sub46 = ta_y42 - floor(ta_y42);
    highp float ta_fade47 = ta_fade1(ta_sub46);
    highp float ta_sub48 = ta_x41 - floor(ta_x41);
    highp float ta_fade49 = ta_fade1(ta_sub48);
    highp float ta_cell50 = ta_cell3(ta_x41, ta_sm44);
    highp float ta_cell51 = ta_cell3(ta_y42, ta_sm44);
    highp float ta_add52 = ta_perm0(ta_cell50) + ta_cell51;
    highp float ta_cell53 = ta_cell3(ta_z43, ta_sm44);
    highp float ta_add54 = ta_perm0(ta_add52) + ta_cell53;
    highp float ta_add55 = ta_perm0(ta_cell50 + 1.0) + ta_cell51;
    highp float ta_add56 = ta_perm0(ta_add55) + ta_cell53;
    highp float ta_sub57 = ta_sub48 - 1.0;
    highp float ta_add58 = ta_perm0(ta_add52 + 1.0) + ta_cell53;
    highp float ta_sub59 = ta_sub46 - 1.0;
    highp float ta_add60 = ta_perm0(ta_add55 + 1.0) + ta_cell53;
    highp float ta_sub61 = ta_sub45 - 1.0;
    highp float ta_lerp62 = ta_lerp2(ta_fade47, ta_lerp2(ta_fade49, ta_grad4(ta_perm0(ta_add54 + 1.0), ta_sub48, ta_sub46, ta_sub61), ta_grad4(ta_perm0(ta_add56 + 1.0), ta_sub57, ta_sub46, ta_sub61)), ta_lerp2(ta_fade49, ta_grad4(ta_perm0(ta_add58 + 1.0), ta_sub48, ta_sub59, ta_sub61), ta_grad4(ta_perm0(ta_add60 + 1.0), ta_sub57, ta_sub59, ta_sub61)));
    return 0.96 * ta_lerp2(ta_fade1(ta_sub45), ta_lerp2(ta_fade47, ta_lerp2(ta_fade49, ta_grad4(ta_perm0(ta_add54), ta_sub48, ta_sub46, ta_sub45), ta_grad4(ta_perm0(ta_add56), ta_sub57, ta_sub46, ta_sub45)), ta_lerp2(ta_fade49, ta_grad4(ta_perm0(ta_add58), ta_sub48, ta_sub59, ta_sub45), ta_grad4(ta_perm0(ta_add60), ta_sub57, ta_sub59, ta_sub45))), ta_lerp62);
}

/* pow(x, y) = 2^(y log2 x): x = m 2^e exactly (m in [sqrt 1/2, sqrt 2]), y e in exact parts, log2 m by the atanh series, 2^w by a polynomial */
highp float ta_pow6(highp float ta_x64, highp float ta_y65)
{
    highp float ta_floor66 = floor(ta_y65);
    highp float ta_mul67 = floor(ta_y65 * 256.0 + 0.5) * 0.00390625;
    highp float ta_abs68 = abs(ta_x64);
    highp float ta_sellt69 = ta_abs68 < 1.8446744073709552e+19 ? ta_abs68 : ta_abs68 * 5.421010862427522e-20;
    highp float ta_sellt70 = ta_sellt69 < 4294967296.0 ? ta_sellt69 : ta_sellt69 * 2.3283064365386963e-10;
    highp float ta_sellt71 = ta_sellt70 < 65536.0 ? ta_sellt70 : ta_sellt70 * 1.52587890625e-05;
    highp float ta_sellt72 = ta_sellt71 < 256.0 ? ta_sellt71 : ta_sellt71 * 0.00390625;
    highp float ta_sellt73 = ta_sellt72 < 16.0 ? ta_sellt72 : ta_sellt72 * 0.0625;
    highp float ta_sellt74 = ta_sellt73 < 4.0 ? ta_sellt73 : ta_sellt73 * 0.25;
    highp float ta_sellt75 = ta_sellt74 < 2.0 ? ta_sellt74 : ta_sellt74 * 0.5;
    highp float ta_sellt76 = ta_sellt75 < 1.0842021724855044e-19 ? ta_sellt75 * 1.8446744073709552e+19 : ta_sellt75;
    highp float ta_sellt77 = ta_sellt76 < 1.0842021724855044e-19 ? ta_sellt76 * 1.8446744073709552e+19 : ta_sellt76;
    highp float ta_sellt78 = ta_sellt77 < 4.656612873077393e-10 ? ta_sellt77 * 4294967296.0 : ta_sellt77;
    highp float ta_sellt79 = ta_sellt78 < 3.0517578125e-05 ? ta_sellt78 * 65536.0 : ta_sellt78;
    highp float ta_sellt80 = ta_sellt79 < 0.0078125 ? ta_sellt79 * 256.0 : ta_sellt79;
    highp float ta_sellt81 = ta_sellt80 < 0.125 ? ta_sellt80 * 16.0 : ta_sellt80;
    highp float ta_sellt82 = ta_sellt81 < 0.5 ? ta_sellt81 * 4.0 : ta_sellt81;
    highp float ta_sellt83 = ta_sellt82 < 1.0 ? ta_sellt82 * 2.0 : ta_sellt82;
    highp float ta_sellt84 = ta_abs68 < 1.8446744073709552e+19 ? 0.0 : 64.0;
    highp float ta_sellt85 = ta_sellt69 < 4294967296.0 ? ta_sellt84 : ta_sellt84 + 32.0;
    highp float ta_sellt86 = ta_sellt70 < 65536.0 ? ta_sellt85 : ta_sellt85 + 16.0;
    highp float ta_sellt87 = ta_sellt71 < 256.0 ? ta_sellt86 : ta_sellt86 + 8.0;
    highp float ta_sellt88 = ta_sellt72 < 16.0 ? ta_sellt87 : ta_sellt87 + 4.0;
    highp float ta_sellt89 = ta_sellt73 < 4.0 ? ta_sellt88 : ta_sellt88 + 2.0;
    highp float ta_sellt90 = ta_sellt74 < 2.0 ? ta_sellt89 : ta_sellt89 + 1.0;
    highp float ta_sellt91 = ta_sellt75 < 1.0842021724855044e-19 ? ta_sellt90 - 64.0 : ta_sellt90;
    highp float ta_sellt92 = ta_sellt76 < 1.0842021724855044e-19 ? ta_sellt91 - 64.0 : ta_sellt91;
    highp float ta_sellt93 = ta_sellt77 < 4.656612873077393e-10 ? ta_sellt92 - 32.0 : ta_sellt92;
    highp float ta_sellt94 = ta_sellt78 < 3.0517578125e-05 ? ta_sellt93 - 16.0 : ta_sellt93;
    highp float ta_sellt95 = ta_sellt79 < 0.0078125 ? ta_sellt94 - 8.0 : ta_sellt94;
    highp float ta_sellt96 = ta_sellt80 < 0.125 ? ta_sellt95 - 4.0 : ta_sellt95;
    highp float ta_sellt97 = ta_sellt81 < 0.5 ? ta_sellt96 - 2.0 : ta_sellt96;
    highp float ta_sellt98 = ta_sellt82 < 1.0 ? ta_sellt97 - 1.0 : ta_sellt97;
    highp float ta_sellt99 = 0.0 < ta_abs68 ? (1.4142135381698608 < ta_sellt83 ? ta_sellt98 + 1.0 : ta_sellt98) : (-1000.0);
    highp float ta_mul100 = ta_mul67 * ta_sellt99;
    highp float ta_floor101 = floor(ta_mul100);
    highp float ta_sellt102 = 0.0 < ta_abs68 ? (1.4142135381698608 < ta_sellt83 ? ta_sellt83 * 0.5 : ta_sellt83) : 1.0;
    highp float ta_div103 = (ta_sellt102 - 1.0) / (ta_sellt102 + 1.0);
    highp float ta_mul104 = ta_div103 * ta_div103;
    highp float ta_mul105 = ta_y65 * ((ta_div103 + ta_div103 * ta_mul104 * (((0.1111111119389534 * ta_mul104 + 0.1428571492433548) * ta_mul104 + 0.20000000298023224) * ta_mul104 + 0.3333333432674408)) * 2.885390043258667);
    highp float ta_floor106 = floor(ta_mul105 + 0.5);
    highp float ta_add107 = ta_mul100 - ta_floor101 + (ta_y65 - ta_mul67) * ta_sellt99 + (ta_mul105 - ta_floor106);
    highp float ta_floor108 = floor(ta_add107 + 0.5);
    highp float ta_sub109 = ta_add107 - ta_floor108;
    highp float ta_min110 = min(max(ta_floor108 + ta_floor101 + ta_floor106, (-151.0)), 129.0);
    highp float ta_mul111 = (((((((1.5252733646775596e-05 * ta_sub109 + 0.0001540352968731895) * ta_sub109 + 0.0013333557872101665) * ta_sub109 + 0.009618128649890423) * ta_sub109 + 0.05550410971045494) * ta_sub109 + 0.24022650718688965) * ta_sub109 + 0.6931471824645996) * ta_sub109 + 1.0) * (127.0 < ta_min110 ? (128.0 < ta_min110 ? 4.0 : 2.0) : 1.0);
    highp float ta_min112 = min(ta_min110, 127.0);
    highp float ta_abs113 = abs(ta_min112);
    highp float ta_floor114 = floor(ta_abs113);
    highp float ta_floor115 = floor(ta_abs113 * 0.5);
    highp float ta_floor116 = floor(ta_abs113 * 0.25);
    highp float ta_mul117 = ta_mul111 * (ta_floor114 - 2.0 * floor(ta_floor114 * 0.5) < 0.5 ? 1.0 : (ta_min112 < 0.0 ? 0.5 : 2.0)) * (ta_floor115 - 2.0 * floor(ta_floor115 * 0.5) < 0.5 ? 1.0 : (ta_min112 < 0.0 ? 0.25 : 4.0)) * (ta_floor116 - 2.0 * floor(ta_floor116 * 0.5) < 0.5 ? 1.0 : (ta_min112 < 0.0 ? 0.0625 : 16.0));
    highp float ta_floor118 = floor(ta_abs113 * 0.125);
    highp float ta_floor119 = floor(ta_abs113 * 0.0625);
    highp float ta_floor120 = floor(ta_abs113 * 0.03125);
    highp float ta_mul121 = ta_mul117 * (ta_floor118 - 2.0 * floor(ta_floor118 * 0.5) < 0.5 ? 1.0 : (ta_min112 < 0.0 ? 0.00390625 : 256.0)) * (ta_floor119 - 2.0 * floor(ta_floor119 * 0.5) < 0.5 ? 1.0 : (ta_min112 < 0.0 ? 1.52587890625e-05 : 65536.0)) * (ta_floor120 - 2.0 * floor(ta_floor120 * 0.5) < 0.5 ? 1.0 : (ta_min112 < 0.0 ? 2.3283064365386963e-10 : 4294967296.0));
    highp float ta_floor122 = floor(ta_abs113 * 0.015625);
    highp float ta_floor123 = floor(ta_abs113 * 0.0078125);
    highp float ta_mul124 = ta_mul121 * (ta_floor122 - 2.0 * floor(ta_floor122 * 0.5) < 0.5 ? 1.0 : (ta_min112 < 0.0 ? 5.421010862427522e-20 : 1.8446744073709552e+19)) * (ta_floor123 - 2.0 * floor(ta_floor123 * 0.5) < 0.5 ? 1.0 : (ta_min112 < 0.0 ? 2.938735877055719e-39 : 1.0));
    return ta_x64 < 0.0 ? ((ta_floor66 < ta_y65 ? 0.0 : ta_floor66 - 2.0 * floor(ta_floor66 * 0.5)) < 0.5 ? ta_mul124 : -ta_mul124) : ta_mul124;
}

highp vec3 ta_color(highp vec3 ta_P, highp float ntime)
{
    highp float ta_clamp126 = min(max(ntime, 0.0), 1.0);
    highp vec3 ta_vadd127 = ta_P * 1.5 + vec3(0.3, 0.1, 0.7);
    highp float ta_add128 = 0.5 + 0.2 * ta_clamp126;
    highp vec3 ta_vscale129 = ta_vadd127 * 2.0;
    highp float ta_mul130 = ta_add128 * ta_add128;
    highp vec3 ta_vscale131 = ta_vadd127 * 4.0;
    highp float ta_add132 = ta_snoise5(ta_vadd127.x, ta_vadd127.y, ta_vadd127.z, 0.0) + ta_add128 * ta_snoise5(ta_vscale129.x, ta_vscale129.y, ta_vscale129.z, 1.0) + ta_mul130 * ta_snoise5(ta_vscale131.x, ta_vscale131.y, ta_vscale131.z, 2.0);
    highp float ta_mul133 = ta_mul130 * ta_add128;
    highp vec3 ta_vscale134 = ta_vadd127 * 8.0;
    highp float ta_mul135 = ta_mul133 * ta_add128;
    highp vec3 ta_vscale136 = ta_vadd127 * 16.0;
    highp float ta_mul137 = ta_mul135 * ta_add128;
    highp vec3 ta_vscale138 = ta_vadd127 * 32.0;
    highp float ta_add139 = ta_add132 + ta_mul133 * ta_snoise5(ta_vscale134.x, ta_vscale134.y, ta_vscale134.z, 3.0) + ta_mul135 * ta_snoise5(ta_vscale136.x, ta_vscale136.y, ta_vscale136.z, 4.0) + ta_mul137 * ta_snoise5(ta_vscale138.x, ta_vscale138.y, ta_vscale138.z, 5.0);
    highp float ta_mul140 = ta_mul137 * ta_add128;
    highp vec3 ta_vscale141 = ta_vadd127 * 64.0;
    highp vec3 ta_vscale142 = ta_vadd127 * 128.0;
    highp float ta_mul143 = 0.5 * (2.5 + (-1.25) * ta_pow6(ta_clamp126, 2.0)) * (ta_add139 + ta_mul140 * ta_snoise5(ta_vscale141.x, ta_vscale141.y, ta_vscale141.z, 6.0) + ta_mul140 * ta_add128 * ta_snoise5(ta_vscale142.x, ta_vscale142.y, ta_vscale142.z, 7.0));
    highp float ta_mul144 = 8.0 * min(max(0.5 + ta_mul143, 0.0), 1.0);
    highp float ta_min145 = min(floor(ta_mul144), 7.0);
    highp vec3 ta_vsellt146 = ta_min145 < 4.0 ? (ta_min145 < 2.0 ? (ta_min145 < 1.0 ? vec3(0.01, 0.02, 0.15) : vec3(0.01, 0.06, 0.3)) : (ta_min145 < 3.0 ? vec3(0.02, 0.15, 0.45) : vec3(0.08, 0.35, 0.6))) : (ta_min145 < 6.0 ? (ta_min145 < 5.0 ? vec3(0.76, 0.7, 0.45) : vec3(0.15, 0.45, 0.1)) : (ta_min145 < 7.0 ? vec3(0.05, 0.28, 0.05) : vec3(0.4, 0.3, 0.2)));
    highp vec3 ta_rgb8 = (ta_vsellt146 * (-1.0) + (ta_min145 < 4.0 ? (ta_min145 < 2.0 ? (ta_min145 < 1.0 ? vec3(0.01, 0.06, 0.3) : vec3(0.02, 0.15, 0.45)) : (ta_min145 < 3.0 ? vec3(0.08, 0.35, 0.6) : vec3(0.76, 0.7, 0.45))) : (ta_min145 < 6.0 ? (ta_min145 < 5.0 ? vec3(0.15, 0.45, 0.1) : vec3(0.05, 0.28, 0.05)) : (ta_min145 < 7.0 ? vec3(0.4, 0.3, 0.2) : vec3(0.95, 0.95, 0.95))))) * (ta_mul144 - ta_min145) + ta_vsellt146;
    return ta_rgb8;
}

highp float ta_srgb14(highp float v)
{
    v = min(max(v, 0.0), 1.0);
    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    highp float ta_frame10 = floor(iTime * 24.0);
    highp float ntime = min(max(ta_frame10, 0.0), 3.0) / 3.0;
    highp float ta_scale11 = min(iResolution.x / 64.0, iResolution.y / 64.0);
    highp vec2 ta_px12 = (fragCoord - 0.5 * (iResolution.xy - ta_scale11 * vec2(64.0, 64.0))) / ta_scale11;
    bool ta_inside13 = ta_px12.x >= 0.0 && ta_px12.y >= 0.0 && ta_px12.x <= 64.0 && ta_px12.y <= 64.0;
    /* The reference camera: orthographic, down -z from z = 4 onto the sphere of radius 1.
     * b^2 - c = r^2 - x^2 - y^2; the nearer root oz - sqrt if it is not
     * behind the origin, else the farther oz + sqrt, else a miss. */
    highp vec3 ta_w150 = vec3((-1.0) + ta_px12.x * 0.03125, (-1.0) + ta_px12.y * 0.03125, 0.0);
    highp float ta_x151 = ta_w150.x;
    highp float ta_y152 = ta_w150.y;
    highp float ta_disc153 = 1.0 - (ta_x151 * ta_x151 + ta_y152 * ta_y152);
    highp float ta_sq154 = sqrt(max(ta_disc153, 0.0));
    highp float ta_z155 = 4.0 < ta_sq154 ? -ta_sq154 : ta_sq154;
    highp float ta_hit156 = ta_disc153 < 0.0 ? 0.0 : (4.0 + ta_sq154 < 0.0 ? 0.0 : 1.0);
    highp vec3 ta_P148 = vec3(ta_x151, ta_y152, ta_z155);
    highp float ta_nx157 = ta_P148.x / 1.0;
    highp float ta_ny158 = ta_P148.y / 1.0;
    highp float ta_nz159 = ta_P148.z / 1.0;
    highp vec3 ta_c149 = ta_color(ta_P148, ntime);
    highp vec3 ta_out9;
    if (ta_hit156 > 0.5) {
        /* Lambert: ambient + (1 - ambient) max(0, N . L) */
        ta_out9 = (ta_c149 * (0.15 + 0.85 * max(0.0, ta_nx157 * (-0.5773502691896258) + ta_ny158 * 0.5773502691896258 + ta_nz159 * 0.5773502691896258)));
    } else {
        ta_out9 = vec3(0.0, 0.0, 0.0);
    }
    if (!ta_inside13)
        ta_out9 = vec3(0.0);
    fragColor = vec4(ta_srgb14(ta_out9.x), ta_srgb14(ta_out9.y), ta_srgb14(ta_out9.z), 1.0);
}
