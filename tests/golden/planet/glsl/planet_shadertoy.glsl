/* texanim Shadertoy form planet (exact mode: the reference noise): generated, do not edit.
 * Paste into Shadertoy's Image tab as it is. The scene's 64 x 64 view is
 * fitted to iResolution; frame i of 4 shows from iTime = i / 24 s, the last
 * one held after the end.
 * Colour is sRGB-encoded, as the 8-bit PNGs of texanim render. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float planet_perm0(highp float planet_v15)
{
    highp float planet_imod16 = planet_v15 - 289.0 * floor((planet_v15 + 0.5) / 289.0);
    highp float planet_mul17 = (34.0 * planet_imod16 + 10.0) * planet_imod16;
    return planet_mul17 - 289.0 * floor((planet_mul17 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float planet_fade1(highp float planet_t19)
{
    return planet_t19 * planet_t19 * planet_t19 * (planet_t19 * (planet_t19 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float planet_lerp2(highp float planet_t21, highp float planet_a22, highp float planet_b23)
{
    return planet_a22 + planet_t21 * (planet_b23 - planet_a22);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float planet_cell3(highp float planet_v25, highp float planet_sm26)
{
    highp float planet_add27 = floor(planet_v25) + planet_sm26;
    highp float planet_sub28 = planet_add27 - 289.0 * floor(planet_add27 * 0.0034602076124567475);
    highp float planet_sellt29 = planet_sub28 < 0.0 ? planet_sub28 + 289.0 : planet_sub28;
    return planet_sellt29 < 288.5 ? planet_sellt29 : planet_sellt29 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
highp float planet_grad4(highp float planet_h31, highp float planet_x32, highp float planet_y33, highp float planet_z34)
{
    highp float planet_imod35 = planet_h31 - 16.0 * floor((planet_h31 + 0.5) / 16.0);
    highp float planet_imod36 = planet_imod35 - 2.0 * floor((planet_imod35 + 0.5) / 2.0);
    highp float planet_sellt37 = planet_imod35 < 7.5 ? planet_x32 : planet_y33;
    highp float planet_floor38 = floor(planet_imod35 * 0.5);
    highp float planet_sellt39 = planet_imod35 < 3.5 ? planet_y33 : (planet_imod35 < 11.5 ? planet_z34 : (planet_imod36 < 0.5 ? planet_x32 : planet_z34));
    return (planet_imod36 < 0.5 ? planet_sellt37 : -planet_sellt37) + (planet_floor38 - 2.0 * floor((planet_floor38 + 0.5) / 2.0) < 0.5 ? planet_sellt39 : -planet_sellt39);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
highp float planet_snoise5(highp float planet_x41, highp float planet_y42, highp float planet_z43, highp float planet_sm44)
{
    highp float planet_sub45 = planet_z43 - floor(planet_z43);
    highp float planet_sub46 = planet_y42 - floor(planet_y42);
    highp float planet_fade47 = planet_fade1(planet_sub46);
    highp float planet_sub48 = planet_x41 - floor(planet_x41);
    highp float planet_fade49 = planet_fade1(planet_sub48);
    highp float planet_cell50 = planet_cell3(planet_x41, planet_sm44);
    highp float planet_cell51 = planet_cell3(planet_y42, planet_sm44);
    highp float planet_add52 = planet_perm0(planet_cell50) + planet_cell51;
    highp float planet_cell53 = planet_cell3(planet_z43, planet_sm44);
    highp float planet_add54 = planet_perm0(planet_add52) + planet_cell53;
    highp float planet_add55 = planet_perm0(planet_cell50 + 1.0) + planet_cell51;
    highp float planet_add56 = planet_perm0(planet_add55) + planet_cell53;
    highp float planet_sub57 = planet_sub48 - 1.0;
    highp float planet_add58 = planet_perm0(planet_add52 + 1.0) + planet_cell53;
    highp float planet_sub59 = planet_sub46 - 1.0;
    highp float planet_add60 = planet_perm0(planet_add55 + 1.0) + planet_cell53;
    highp float planet_sub61 = planet_sub45 - 1.0;
    highp float planet_lerp62 = planet_lerp2(planet_fade47, planet_lerp2(planet_fade49, planet_grad4(planet_perm0(planet_add54 + 1.0), planet_sub48, planet_sub46, planet_sub61), planet_grad4(planet_perm0(planet_add56 + 1.0), planet_sub57, planet_sub46, planet_sub61)), planet_lerp2(planet_fade49, planet_grad4(planet_perm0(planet_add58 + 1.0), planet_sub48, planet_sub59, planet_sub61), planet_grad4(planet_perm0(planet_add60 + 1.0), planet_sub57, planet_sub59, planet_sub61)));
    return 0.96 * planet_lerp2(planet_fade1(planet_sub45), planet_lerp2(planet_fade47, planet_lerp2(planet_fade49, planet_grad4(planet_perm0(planet_add54), planet_sub48, planet_sub46, planet_sub45), planet_grad4(planet_perm0(planet_add56), planet_sub57, planet_sub46, planet_sub45)), planet_lerp2(planet_fade49, planet_grad4(planet_perm0(planet_add58), planet_sub48, planet_sub59, planet_sub45), planet_grad4(planet_perm0(planet_add60), planet_sub57, planet_sub59, planet_sub45))), planet_lerp62);
}

/* pow(x, y) = 2^(y log2 x): x = m 2^e exactly (m in [sqrt 1/2, sqrt 2]), y e in exact parts, log2 m by the atanh series, 2^w by a polynomial */
highp float planet_pow6(highp float planet_x64, highp float planet_y65)
{
    highp float planet_floor66 = floor(planet_y65);
    highp float planet_mul67 = floor(planet_y65 * 256.0 + 0.5) * 0.00390625;
    highp float planet_abs68 = abs(planet_x64);
    highp float planet_sellt69 = planet_abs68 < 1.8446744073709552e+19 ? planet_abs68 : planet_abs68 * 5.421010862427522e-20;
    highp float planet_sellt70 = planet_sellt69 < 4294967296.0 ? planet_sellt69 : planet_sellt69 * 2.3283064365386963e-10;
    highp float planet_sellt71 = planet_sellt70 < 65536.0 ? planet_sellt70 : planet_sellt70 * 1.52587890625e-05;
    highp float planet_sellt72 = planet_sellt71 < 256.0 ? planet_sellt71 : planet_sellt71 * 0.00390625;
    highp float planet_sellt73 = planet_sellt72 < 16.0 ? planet_sellt72 : planet_sellt72 * 0.0625;
    highp float planet_sellt74 = planet_sellt73 < 4.0 ? planet_sellt73 : planet_sellt73 * 0.25;
    highp float planet_sellt75 = planet_sellt74 < 2.0 ? planet_sellt74 : planet_sellt74 * 0.5;
    highp float planet_sellt76 = planet_sellt75 < 1.0842021724855044e-19 ? planet_sellt75 * 1.8446744073709552e+19 : planet_sellt75;
    highp float planet_sellt77 = planet_sellt76 < 1.0842021724855044e-19 ? planet_sellt76 * 1.8446744073709552e+19 : planet_sellt76;
    highp float planet_sellt78 = planet_sellt77 < 4.656612873077393e-10 ? planet_sellt77 * 4294967296.0 : planet_sellt77;
    highp float planet_sellt79 = planet_sellt78 < 3.0517578125e-05 ? planet_sellt78 * 65536.0 : planet_sellt78;
    highp float planet_sellt80 = planet_sellt79 < 0.0078125 ? planet_sellt79 * 256.0 : planet_sellt79;
    highp float planet_sellt81 = planet_sellt80 < 0.125 ? planet_sellt80 * 16.0 : planet_sellt80;
    highp float planet_sellt82 = planet_sellt81 < 0.5 ? planet_sellt81 * 4.0 : planet_sellt81;
    highp float planet_sellt83 = planet_sellt82 < 1.0 ? planet_sellt82 * 2.0 : planet_sellt82;
    highp float planet_sellt84 = planet_abs68 < 1.8446744073709552e+19 ? 0.0 : 64.0;
    highp float planet_sellt85 = planet_sellt69 < 4294967296.0 ? planet_sellt84 : planet_sellt84 + 32.0;
    highp float planet_sellt86 = planet_sellt70 < 65536.0 ? planet_sellt85 : planet_sellt85 + 16.0;
    highp float planet_sellt87 = planet_sellt71 < 256.0 ? planet_sellt86 : planet_sellt86 + 8.0;
    highp float planet_sellt88 = planet_sellt72 < 16.0 ? planet_sellt87 : planet_sellt87 + 4.0;
    highp float planet_sellt89 = planet_sellt73 < 4.0 ? planet_sellt88 : planet_sellt88 + 2.0;
    highp float planet_sellt90 = planet_sellt74 < 2.0 ? planet_sellt89 : planet_sellt89 + 1.0;
    highp float planet_sellt91 = planet_sellt75 < 1.0842021724855044e-19 ? planet_sellt90 - 64.0 : planet_sellt90;
    highp float planet_sellt92 = planet_sellt76 < 1.0842021724855044e-19 ? planet_sellt91 - 64.0 : planet_sellt91;
    highp float planet_sellt93 = planet_sellt77 < 4.656612873077393e-10 ? planet_sellt92 - 32.0 : planet_sellt92;
    highp float planet_sellt94 = planet_sellt78 < 3.0517578125e-05 ? planet_sellt93 - 16.0 : planet_sellt93;
    highp float planet_sellt95 = planet_sellt79 < 0.0078125 ? planet_sellt94 - 8.0 : planet_sellt94;
    highp float planet_sellt96 = planet_sellt80 < 0.125 ? planet_sellt95 - 4.0 : planet_sellt95;
    highp float planet_sellt97 = planet_sellt81 < 0.5 ? planet_sellt96 - 2.0 : planet_sellt96;
    highp float planet_sellt98 = planet_sellt82 < 1.0 ? planet_sellt97 - 1.0 : planet_sellt97;
    highp float planet_sellt99 = 0.0 < planet_abs68 ? (1.4142135381698608 < planet_sellt83 ? planet_sellt98 + 1.0 : planet_sellt98) : (-1000.0);
    highp float planet_mul100 = planet_mul67 * planet_sellt99;
    highp float planet_floor101 = floor(planet_mul100);
    highp float planet_sellt102 = 0.0 < planet_abs68 ? (1.4142135381698608 < planet_sellt83 ? planet_sellt83 * 0.5 : planet_sellt83) : 1.0;
    highp float planet_div103 = (planet_sellt102 - 1.0) / (planet_sellt102 + 1.0);
    highp float planet_mul104 = planet_div103 * planet_div103;
    highp float planet_mul105 = planet_y65 * ((planet_div103 + planet_div103 * planet_mul104 * (((0.1111111119389534 * planet_mul104 + 0.1428571492433548) * planet_mul104 + 0.20000000298023224) * planet_mul104 + 0.3333333432674408)) * 2.885390043258667);
    highp float planet_floor106 = floor(planet_mul105 + 0.5);
    highp float planet_add107 = planet_mul100 - planet_floor101 + (planet_y65 - planet_mul67) * planet_sellt99 + (planet_mul105 - planet_floor106);
    highp float planet_floor108 = floor(planet_add107 + 0.5);
    highp float planet_sub109 = planet_add107 - planet_floor108;
    highp float planet_min110 = min(max(planet_floor108 + planet_floor101 + planet_floor106, (-151.0)), 129.0);
    highp float planet_mul111 = (((((((1.5252733646775596e-05 * planet_sub109 + 0.0001540352968731895) * planet_sub109 + 0.0013333557872101665) * planet_sub109 + 0.009618128649890423) * planet_sub109 + 0.05550410971045494) * planet_sub109 + 0.24022650718688965) * planet_sub109 + 0.6931471824645996) * planet_sub109 + 1.0) * (127.0 < planet_min110 ? (128.0 < planet_min110 ? 4.0 : 2.0) : 1.0);
    highp float planet_min112 = min(planet_min110, 127.0);
    highp float planet_abs113 = abs(planet_min112);
    highp float planet_floor114 = floor(planet_abs113);
    highp float planet_floor115 = floor(planet_abs113 * 0.5);
    highp float planet_floor116 = floor(planet_abs113 * 0.25);
    highp float planet_mul117 = planet_mul111 * (planet_floor114 - 2.0 * floor(planet_floor114 * 0.5) < 0.5 ? 1.0 : (planet_min112 < 0.0 ? 0.5 : 2.0)) * (planet_floor115 - 2.0 * floor(planet_floor115 * 0.5) < 0.5 ? 1.0 : (planet_min112 < 0.0 ? 0.25 : 4.0)) * (planet_floor116 - 2.0 * floor(planet_floor116 * 0.5) < 0.5 ? 1.0 : (planet_min112 < 0.0 ? 0.0625 : 16.0));
    highp float planet_floor118 = floor(planet_abs113 * 0.125);
    highp float planet_floor119 = floor(planet_abs113 * 0.0625);
    highp float planet_floor120 = floor(planet_abs113 * 0.03125);
    highp float planet_mul121 = planet_mul117 * (planet_floor118 - 2.0 * floor(planet_floor118 * 0.5) < 0.5 ? 1.0 : (planet_min112 < 0.0 ? 0.00390625 : 256.0)) * (planet_floor119 - 2.0 * floor(planet_floor119 * 0.5) < 0.5 ? 1.0 : (planet_min112 < 0.0 ? 1.52587890625e-05 : 65536.0)) * (planet_floor120 - 2.0 * floor(planet_floor120 * 0.5) < 0.5 ? 1.0 : (planet_min112 < 0.0 ? 2.3283064365386963e-10 : 4294967296.0));
    highp float planet_floor122 = floor(planet_abs113 * 0.015625);
    highp float planet_floor123 = floor(planet_abs113 * 0.0078125);
    highp float planet_mul124 = planet_mul121 * (planet_floor122 - 2.0 * floor(planet_floor122 * 0.5) < 0.5 ? 1.0 : (planet_min112 < 0.0 ? 5.421010862427522e-20 : 1.8446744073709552e+19)) * (planet_floor123 - 2.0 * floor(planet_floor123 * 0.5) < 0.5 ? 1.0 : (planet_min112 < 0.0 ? 2.938735877055719e-39 : 1.0));
    return planet_x64 < 0.0 ? ((planet_floor66 < planet_y65 ? 0.0 : planet_floor66 - 2.0 * floor(planet_floor66 * 0.5)) < 0.5 ? planet_mul124 : -planet_mul124) : planet_mul124;
}

highp vec3 planet_color(highp vec3 planet_P, highp float ntime)
{
    highp float planet_clamp126 = min(max(ntime, 0.0), 1.0);
    highp vec3 planet_vadd127 = planet_P * 1.5 + vec3(0.3, 0.1, 0.7);
    highp float planet_add128 = 0.5 + 0.2 * planet_clamp126;
    highp vec3 planet_vscale129 = planet_vadd127 * 2.0;
    highp float planet_mul130 = planet_add128 * planet_add128;
    highp vec3 planet_vscale131 = planet_vadd127 * 4.0;
    highp float planet_add132 = planet_snoise5(planet_vadd127.x, planet_vadd127.y, planet_vadd127.z, 0.0) + planet_add128 * planet_snoise5(planet_vscale129.x, planet_vscale129.y, planet_vscale129.z, 1.0) + planet_mul130 * planet_snoise5(planet_vscale131.x, planet_vscale131.y, planet_vscale131.z, 2.0);
    highp float planet_mul133 = planet_mul130 * planet_add128;
    highp vec3 planet_vscale134 = planet_vadd127 * 8.0;
    highp float planet_mul135 = planet_mul133 * planet_add128;
    highp vec3 planet_vscale136 = planet_vadd127 * 16.0;
    highp float planet_mul137 = planet_mul135 * planet_add128;
    highp vec3 planet_vscale138 = planet_vadd127 * 32.0;
    highp float planet_add139 = planet_add132 + planet_mul133 * planet_snoise5(planet_vscale134.x, planet_vscale134.y, planet_vscale134.z, 3.0) + planet_mul135 * planet_snoise5(planet_vscale136.x, planet_vscale136.y, planet_vscale136.z, 4.0) + planet_mul137 * planet_snoise5(planet_vscale138.x, planet_vscale138.y, planet_vscale138.z, 5.0);
    highp float planet_mul140 = planet_mul137 * planet_add128;
    highp vec3 planet_vscale141 = planet_vadd127 * 64.0;
    highp vec3 planet_vscale142 = planet_vadd127 * 128.0;
    highp float planet_mul143 = 0.5 * (2.5 + (-1.25) * planet_pow6(planet_clamp126, 2.0)) * (planet_add139 + planet_mul140 * planet_snoise5(planet_vscale141.x, planet_vscale141.y, planet_vscale141.z, 6.0) + planet_mul140 * planet_add128 * planet_snoise5(planet_vscale142.x, planet_vscale142.y, planet_vscale142.z, 7.0));
    highp float planet_mul144 = 8.0 * min(max(0.5 + planet_mul143, 0.0), 1.0);
    highp float planet_min145 = min(floor(planet_mul144), 7.0);
    highp vec3 planet_vsellt146 = planet_min145 < 4.0 ? (planet_min145 < 2.0 ? (planet_min145 < 1.0 ? vec3(0.01, 0.02, 0.15) : vec3(0.01, 0.06, 0.3)) : (planet_min145 < 3.0 ? vec3(0.02, 0.15, 0.45) : vec3(0.08, 0.35, 0.6))) : (planet_min145 < 6.0 ? (planet_min145 < 5.0 ? vec3(0.76, 0.7, 0.45) : vec3(0.15, 0.45, 0.1)) : (planet_min145 < 7.0 ? vec3(0.05, 0.28, 0.05) : vec3(0.4, 0.3, 0.2)));
    highp vec3 planet_rgb8 = (planet_vsellt146 * (-1.0) + (planet_min145 < 4.0 ? (planet_min145 < 2.0 ? (planet_min145 < 1.0 ? vec3(0.01, 0.06, 0.3) : vec3(0.02, 0.15, 0.45)) : (planet_min145 < 3.0 ? vec3(0.08, 0.35, 0.6) : vec3(0.76, 0.7, 0.45))) : (planet_min145 < 6.0 ? (planet_min145 < 5.0 ? vec3(0.15, 0.45, 0.1) : vec3(0.05, 0.28, 0.05)) : (planet_min145 < 7.0 ? vec3(0.4, 0.3, 0.2) : vec3(0.95, 0.95, 0.95))))) * (planet_mul144 - planet_min145) + planet_vsellt146;
    return planet_rgb8;
}

highp float planet_srgb14(highp float v)
{
    v = min(max(v, 0.0), 1.0);
    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    highp float planet_frame10 = floor(iTime * 24.0);
    highp float ntime = min(max(planet_frame10, 0.0), 3.0) / 3.0;
    highp float planet_scale11 = min(iResolution.x / 64.0, iResolution.y / 64.0);
    highp vec2 planet_px12 = (fragCoord - 0.5 * (iResolution.xy - planet_scale11 * vec2(64.0, 64.0))) / planet_scale11;
    bool planet_inside13 = planet_px12.x >= 0.0 && planet_px12.y >= 0.0 && planet_px12.x <= 64.0 && planet_px12.y <= 64.0;
    /* The reference camera: orthographic, down -z from z = 4 onto the sphere of radius 1.
     * b^2 - c = r^2 - x^2 - y^2; the nearer root oz - sqrt if it is not
     * behind the origin, else the farther oz + sqrt, else a miss. */
    highp vec3 planet_w150 = vec3((-1.0) + planet_px12.x * 0.03125, (-1.0) + planet_px12.y * 0.03125, 0.0);
    highp float planet_x151 = planet_w150.x;
    highp float planet_y152 = planet_w150.y;
    highp float planet_disc153 = 1.0 - (planet_x151 * planet_x151 + planet_y152 * planet_y152);
    highp float planet_sq154 = sqrt(max(planet_disc153, 0.0));
    highp float planet_z155 = 4.0 < planet_sq154 ? -planet_sq154 : planet_sq154;
    highp float planet_hit156 = planet_disc153 < 0.0 ? 0.0 : (4.0 + planet_sq154 < 0.0 ? 0.0 : 1.0);
    highp vec3 planet_P148 = vec3(planet_x151, planet_y152, planet_z155);
    highp float planet_nx157 = planet_P148.x / 1.0;
    highp float planet_ny158 = planet_P148.y / 1.0;
    highp float planet_nz159 = planet_P148.z / 1.0;
    highp vec3 planet_c149 = planet_color(planet_P148, ntime);
    highp vec3 planet_out9;
    if (planet_hit156 > 0.5) {
        /* Lambert: ambient + (1 - ambient) max(0, N . L) */
        planet_out9 = (planet_c149 * (0.15 + 0.85 * max(0.0, planet_nx157 * (-0.5773502691896258) + planet_ny158 * 0.5773502691896258 + planet_nz159 * 0.5773502691896258)));
    } else {
        planet_out9 = vec3(0.0, 0.0, 0.0);
    }
    if (!planet_inside13)
        planet_out9 = vec3(0.0);
    fragColor = vec4(planet_srgb14(planet_out9.x), planet_srgb14(planet_out9.y), planet_srgb14(planet_out9.z), 1.0);
}
