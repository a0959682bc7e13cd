#version 300 es
/* texanim fragment shader planet (exact mode: the reference noise): generated, do not edit.
 * Draws the scene's view at 64 x 64 pixels (gl_FragCoord) in linear RGB,
 * as texanim render does; set the uniform ntime (frame i of 4: ntime = i / (N - 1)). */
precision highp float;
precision highp int;
#if defined(GL_ES) && !defined(GL_FRAGMENT_PRECISION_HIGH)
#error "texanim needs highp floats in fragment shaders"
#endif

uniform highp float ntime;
out highp vec4 planet_frag;

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float planet_perm0(highp float planet_v10)
{
    highp float planet_imod11 = planet_v10 - 289.0 * floor((planet_v10 + 0.5) / 289.0);
    highp float planet_mul12 = (34.0 * planet_imod11 + 10.0) * planet_imod11;
    return planet_mul12 - 289.0 * floor((planet_mul12 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float planet_fade1(highp float planet_t14)
{
    return planet_t14 * planet_t14 * planet_t14 * (planet_t14 * (planet_t14 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float planet_lerp2(highp float planet_t16, highp float planet_a17, highp float planet_b18)
{
    return planet_a17 + planet_t16 * (planet_b18 - planet_a17);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float planet_cell3(highp float planet_v20, highp float planet_sm21)
{
    highp float planet_add22 = floor(planet_v20) + planet_sm21;
    highp float planet_sub23 = planet_add22 - 289.0 * floor(planet_add22 * 0.0034602076124567475);
    highp float planet_sellt24 = planet_sub23 < 0.0 ? planet_sub23 + 289.0 : planet_sub23;
    return planet_sellt24 < 288.5 ? planet_sellt24 : planet_sellt24 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
highp float planet_grad4(highp float planet_h26, highp float planet_x27, highp float planet_y28, highp float planet_z29)
{
    highp float planet_imod30 = planet_h26 - 16.0 * floor((planet_h26 + 0.5) / 16.0);
    highp float planet_imod31 = planet_imod30 - 2.0 * floor((planet_imod30 + 0.5) / 2.0);
    highp float planet_sellt32 = planet_imod30 < 7.5 ? planet_x27 : planet_y28;
    highp float planet_floor33 = floor(planet_imod30 * 0.5);
    highp float planet_sellt34 = planet_imod30 < 3.5 ? planet_y28 : (planet_imod30 < 11.5 ? planet_z29 : (planet_imod31 < 0.5 ? planet_x27 : planet_z29));
    return (planet_imod31 < 0.5 ? planet_sellt32 : -planet_sellt32) + (planet_floor33 - 2.0 * floor((planet_floor33 + 0.5) / 2.0) < 0.5 ? planet_sellt34 : -planet_sellt34);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
highp float planet_snoise5(highp float planet_x36, highp float planet_y37, highp float planet_z38, highp float planet_sm39)
{
    highp float planet_sub40 = planet_z38 - floor(planet_z38);
    highp float planet_sub41 = planet_y37 - floor(planet_y37);
    highp float planet_fade42 = planet_fade1(planet_sub41);
    highp float planet_sub43 = planet_x36 - floor(planet_x36);
    highp float planet_fade44 = planet_fade1(planet_sub43);
    highp float planet_cell45 = planet_cell3(planet_x36, planet_sm39);
    highp float planet_cell46 = planet_cell3(planet_y37, planet_sm39);
    highp float planet_add47 = planet_perm0(planet_cell45) + planet_cell46;
    highp float planet_cell48 = planet_cell3(planet_z38, planet_sm39);
    highp float planet_add49 = planet_perm0(planet_add47) + planet_cell48;
    highp float planet_add50 = planet_perm0(planet_cell45 + 1.0) + planet_cell46;
    highp float planet_add51 = planet_perm0(planet_add50) + planet_cell48;
    highp float planet_sub52 = planet_sub43 - 1.0;
    highp float planet_add53 = planet_perm0(planet_add47 + 1.0) + planet_cell48;
    highp float planet_sub54 = planet_sub41 - 1.0;
    highp float planet_add55 = planet_perm0(planet_add50 + 1.0) + planet_cell48;
    highp float planet_sub56 = planet_sub40 - 1.0;
    highp float planet_lerp57 = planet_lerp2(planet_fade42, planet_lerp2(planet_fade44, planet_grad4(planet_perm0(planet_add49 + 1.0), planet_sub43, planet_sub41, planet_sub56), planet_grad4(planet_perm0(planet_add51 + 1.0), planet_sub52, planet_sub41, planet_sub56)), planet_lerp2(planet_fade44, planet_grad4(planet_perm0(planet_add53 + 1.0), planet_sub43, planet_sub54, planet_sub56), planet_grad4(planet_perm0(planet_add55 + 1.0), planet_sub52, planet_sub54, planet_sub56)));
    return 0.96 * planet_lerp2(planet_fade1(planet_sub40), planet_lerp2(planet_fade42, planet_lerp2(planet_fade44, planet_grad4(planet_perm0(planet_add49), planet_sub43, planet_sub41, planet_sub40), planet_grad4(planet_perm0(planet_add51), planet_sub52, planet_sub41, planet_sub40)), planet_lerp2(planet_fade44, planet_grad4(planet_perm0(planet_add53), planet_sub43, planet_sub54, planet_sub40), planet_grad4(planet_perm0(planet_add55), planet_sub52, planet_sub54, planet_sub40))), planet_lerp57);
}

/* pow(x, y) = 2^(y log2 x): x = m 2^e exactly (m in [sqrt 1/2, sqrt 2]), y e in exact parts, log2 m by the atanh series, 2^w by a polynomial */
highp float planet_pow6(highp float planet_x59, highp float planet_y60)
{
    highp float planet_floor61 = floor(planet_y60);
    highp float planet_mul62 = floor(planet_y60 * 256.0 + 0.5) * 0.00390625;
    highp float planet_abs63 = abs(planet_x59);
    highp float planet_sellt64 = planet_abs63 < 1.8446744073709552e+19 ? planet_abs63 : planet_abs63 * 5.421010862427522e-20;
    highp float planet_sellt65 = planet_sellt64 < 4294967296.0 ? planet_sellt64 : planet_sellt64 * 2.3283064365386963e-10;
    highp float planet_sellt66 = planet_sellt65 < 65536.0 ? planet_sellt65 : planet_sellt65 * 1.52587890625e-05;
    highp float planet_sellt67 = planet_sellt66 < 256.0 ? planet_sellt66 : planet_sellt66 * 0.00390625;
    highp float planet_sellt68 = planet_sellt67 < 16.0 ? planet_sellt67 : planet_sellt67 * 0.0625;
    highp float planet_sellt69 = planet_sellt68 < 4.0 ? planet_sellt68 : planet_sellt68 * 0.25;
    highp float planet_sellt70 = planet_sellt69 < 2.0 ? planet_sellt69 : planet_sellt69 * 0.5;
    highp float planet_sellt71 = planet_sellt70 < 1.0842021724855044e-19 ? planet_sellt70 * 1.8446744073709552e+19 : planet_sellt70;
    highp float planet_sellt72 = planet_sellt71 < 1.0842021724855044e-19 ? planet_sellt71 * 1.8446744073709552e+19 : planet_sellt71;
    highp float planet_sellt73 = planet_sellt72 < 4.656612873077393e-10 ? planet_sellt72 * 4294967296.0 : planet_sellt72;
    highp float planet_sellt74 = planet_sellt73 < 3.0517578125e-05 ? planet_sellt73 * 65536.0 : planet_sellt73;
    highp float planet_sellt75 = planet_sellt74 < 0.0078125 ? planet_sellt74 * 256.0 : planet_sellt74;
    highp float planet_sellt76 = planet_sellt75 < 0.125 ? planet_sellt75 * 16.0 : planet_sellt75;
    highp float planet_sellt77 = planet_sellt76 < 0.5 ? planet_sellt76 * 4.0 : planet_sellt76;
    highp float planet_sellt78 = planet_sellt77 < 1.0 ? planet_sellt77 * 2.0 : planet_sellt77;
    highp float planet_sellt79 = planet_abs63 < 1.8446744073709552e+19 ? 0.0 : 64.0;
    highp float planet_sellt80 = planet_sellt64 < 4294967296.0 ? planet_sellt79 : planet_sellt79 + 32.0;
    highp float planet_sellt81 = planet_sellt65 < 65536.0 ? planet_sellt80 : planet_sellt80 + 16.0;
    highp float planet_sellt82 = planet_sellt66 < 256.0 ? planet_sellt81 : planet_sellt81 + 8.0;
    highp float planet_sellt83 = planet_sellt67 < 16.0 ? planet_sellt82 : planet_sellt82 + 4.0;
    highp float planet_sellt84 = planet_sellt68 < 4.0 ? planet_sellt83 : planet_sellt83 + 2.0;
    highp float planet_sellt85 = planet_sellt69 < 2.0 ? planet_sellt84 : planet_sellt84 + 1.0;
    highp float planet_sellt86 = planet_sellt70 < 1.0842021724855044e-19 ? planet_sellt85 - 64.0 : planet_sellt85;
    highp float planet_sellt87 = planet_sellt71 < 1.0842021724855044e-19 ? planet_sellt86 - 64.0 : planet_sellt86;
    highp float planet_sellt88 = planet_sellt72 < 4.656612873077393e-10 ? planet_sellt87 - 32.0 : planet_sellt87;
    highp float planet_sellt89 = planet_sellt73 < 3.0517578125e-05 ? planet_sellt88 - 16.0 : planet_sellt88;
    highp float planet_sellt90 = planet_sellt74 < 0.0078125 ? planet_sellt89 - 8.0 : planet_sellt89;
    highp float planet_sellt91 = planet_sellt75 < 0.125 ? planet_sellt90 - 4.0 : planet_sellt90;
    highp float planet_sellt92 = planet_sellt76 < 0.5 ? planet_sellt91 - 2.0 : planet_sellt91;
    highp float planet_sellt93 = planet_sellt77 < 1.0 ? planet_sellt92 - 1.0 : planet_sellt92;
    highp float planet_sellt94 = 0.0 < planet_abs63 ? (1.4142135381698608 < planet_sellt78 ? planet_sellt93 + 1.0 : planet_sellt93) : (-1000.0);
    highp float planet_mul95 = planet_mul62 * planet_sellt94;
    highp float planet_floor96 = floor(planet_mul95);
    highp float planet_sellt97 = 0.0 < planet_abs63 ? (1.4142135381698608 < planet_sellt78 ? planet_sellt78 * 0.5 : planet_sellt78) : 1.0;
    highp float planet_div98 = (planet_sellt97 - 1.0) / (planet_sellt97 + 1.0);
    highp float planet_mul99 = planet_div98 * planet_div98;
    highp float planet_mul100 = planet_y60 * ((planet_div98 + planet_div98 * planet_mul99 * (((0.1111111119389534 * planet_mul99 + 0.1428571492433548) * planet_mul99 + 0.20000000298023224) * planet_mul99 + 0.3333333432674408)) * 2.885390043258667);
    highp float planet_floor101 = floor(planet_mul100 + 0.5);
    highp float planet_add102 = planet_mul95 - planet_floor96 + (planet_y60 - planet_mul62) * planet_sellt94 + (planet_mul100 - planet_floor101);
    highp float planet_floor103 = floor(planet_add102 + 0.5);
    highp float planet_sub104 = planet_add102 - planet_floor103;
    highp float planet_min105 = min(max(planet_floor103 + planet_floor96 + planet_floor101, (-151.0)), 129.0);
    highp float planet_mul106 = (((((((1.5252733646775596e-05 * planet_sub104 + 0.0001540352968731895) * planet_sub104 + 0.0013333557872101665) * planet_sub104 + 0.009618128649890423) * planet_sub104 + 0.05550410971045494) * planet_sub104 + 0.24022650718688965) * planet_sub104 + 0.6931471824645996) * planet_sub104 + 1.0) * (127.0 < planet_min105 ? (128.0 < planet_min105 ? 4.0 : 2.0) : 1.0);
    highp float planet_min107 = min(planet_min105, 127.0);
    highp float planet_abs108 = abs(planet_min107);
    highp float planet_floor109 = floor(planet_abs108);
    highp float planet_floor110 = floor(planet_abs108 * 0.5);
    highp float planet_floor111 = floor(planet_abs108 * 0.25);
    highp float planet_mul112 = planet_mul106 * (planet_floor109 - 2.0 * floor(planet_floor109 * 0.5) < 0.5 ? 1.0 : (planet_min107 < 0.0 ? 0.5 : 2.0)) * (planet_floor110 - 2.0 * floor(planet_floor110 * 0.5) < 0.5 ? 1.0 : (planet_min107 < 0.0 ? 0.25 : 4.0)) * (planet_floor111 - 2.0 * floor(planet_floor111 * 0.5) < 0.5 ? 1.0 : (planet_min107 < 0.0 ? 0.0625 : 16.0));
    highp float planet_floor113 = floor(planet_abs108 * 0.125);
    highp float planet_floor114 = floor(planet_abs108 * 0.0625);
    highp float planet_floor115 = floor(planet_abs108 * 0.03125);
    highp float planet_mul116 = planet_mul112 * (planet_floor113 - 2.0 * floor(planet_floor113 * 0.5) < 0.5 ? 1.0 : (planet_min107 < 0.0 ? 0.00390625 : 256.0)) * (planet_floor114 - 2.0 * floor(planet_floor114 * 0.5) < 0.5 ? 1.0 : (planet_min107 < 0.0 ? 1.52587890625e-05 : 65536.0)) * (planet_floor115 - 2.0 * floor(planet_floor115 * 0.5) < 0.5 ? 1.0 : (planet_min107 < 0.0 ? 2.3283064365386963e-10 : 4294967296.0));
    highp float planet_floor117 = floor(planet_abs108 * 0.015625);
    highp float planet_floor118 = floor(planet_abs108 * 0.0078125);
    highp float planet_mul119 = planet_mul116 * (planet_floor117 - 2.0 * floor(planet_floor117 * 0.5) < 0.5 ? 1.0 : (planet_min107 < 0.0 ? 5.421010862427522e-20 : 1.8446744073709552e+19)) * (planet_floor118 - 2.0 * floor(planet_floor118 * 0.5) < 0.5 ? 1.0 : (planet_min107 < 0.0 ? 2.938735877055719e-39 : 1.0));
    return planet_x59 < 0.0 ? ((planet_floor61 < planet_y60 ? 0.0 : planet_floor61 - 2.0 * floor(planet_floor61 * 0.5)) < 0.5 ? planet_mul119 : -planet_mul119) : planet_mul119;
}

highp vec3 planet_color(highp vec3 planet_P, highp float ntime)
{
    highp float planet_clamp121 = min(max(ntime, 0.0), 1.0);
    highp vec3 planet_vadd122 = planet_P * 1.5 + vec3(0.3, 0.1, 0.7);
    highp float planet_add123 = 0.5 + 0.2 * planet_clamp121;
    highp vec3 planet_vscale124 = planet_vadd122 * 2.0;
    highp float planet_mul125 = planet_add123 * planet_add123;
    highp vec3 planet_vscale126 = planet_vadd122 * 4.0;
    highp float planet_add127 = planet_snoise5(planet_vadd122.x, planet_vadd122.y, planet_vadd122.z, 0.0) + planet_add123 * planet_snoise5(planet_vscale124.x, planet_vscale124.y, planet_vscale124.z, 1.0) + planet_mul125 * planet_snoise5(planet_vscale126.x, planet_vscale126.y, planet_vscale126.z, 2.0);
    highp float planet_mul128 = planet_mul125 * planet_add123;
    highp vec3 planet_vscale129 = planet_vadd122 * 8.0;
    highp float planet_mul130 = planet_mul128 * planet_add123;
    highp vec3 planet_vscale131 = planet_vadd122 * 16.0;
    highp float planet_mul132 = planet_mul130 * planet_add123;
    highp vec3 planet_vscale133 = planet_vadd122 * 32.0;
    highp float planet_add134 = planet_add127 + planet_mul128 * planet_snoise5(planet_vscale129.x, planet_vscale129.y, planet_vscale129.z, 3.0) + planet_mul130 * planet_snoise5(planet_vscale131.x, planet_vscale131.y, planet_vscale131.z, 4.0) + planet_mul132 * planet_snoise5(planet_vscale133.x, planet_vscale133.y, planet_vscale133.z, 5.0);
    highp float planet_mul135 = planet_mul132 * planet_add123;
    highp vec3 planet_vscale136 = planet_vadd122 * 64.0;
    highp vec3 planet_vscale137 = planet_vadd122 * 128.0;
    highp float planet_mul138 = 0.5 * (2.5 + (-1.25) * planet_pow6(planet_clamp121, 2.0)) * (planet_add134 + planet_mul135 * planet_snoise5(planet_vscale136.x, planet_vscale136.y, planet_vscale136.z, 6.0) + planet_mul135 * planet_add123 * planet_snoise5(planet_vscale137.x, planet_vscale137.y, planet_vscale137.z, 7.0));
    highp float planet_mul139 = 8.0 * min(max(0.5 + planet_mul138, 0.0), 1.0);
    highp float planet_min140 = min(floor(planet_mul139), 7.0);
    highp vec3 planet_vsellt141 = planet_min140 < 4.0 ? (planet_min140 < 2.0 ? (planet_min140 < 1.0 ? vec3(0.01, 0.02, 0.15) : vec3(0.01, 0.06, 0.3)) : (planet_min140 < 3.0 ? vec3(0.02, 0.15, 0.45) : vec3(0.08, 0.35, 0.6))) : (planet_min140 < 6.0 ? (planet_min140 < 5.0 ? vec3(0.76, 0.7, 0.45) : vec3(0.15, 0.45, 0.1)) : (planet_min140 < 7.0 ? vec3(0.05, 0.28, 0.05) : vec3(0.4, 0.3, 0.2)));
    highp vec3 planet_rgb8 = (planet_vsellt141 * (-1.0) + (planet_min140 < 4.0 ? (planet_min140 < 2.0 ? (planet_min140 < 1.0 ? vec3(0.01, 0.06, 0.3) : vec3(0.02, 0.15, 0.45)) : (planet_min140 < 3.0 ? vec3(0.08, 0.35, 0.6) : vec3(0.76, 0.7, 0.45))) : (planet_min140 < 6.0 ? (planet_min140 < 5.0 ? vec3(0.15, 0.45, 0.1) : vec3(0.05, 0.28, 0.05)) : (planet_min140 < 7.0 ? vec3(0.4, 0.3, 0.2) : vec3(0.95, 0.95, 0.95))))) * (planet_mul139 - planet_min140) + planet_vsellt141;
    return planet_rgb8;
}

void main()
{
    /* The reference camera: orthographic, down -z from z = 4 onto the sphere of radius 1.
     * b^2 - c = r^2 - x^2 - y^2; the nearer root oz - sqrt if it is not
     * behind the origin, else the farther oz + sqrt, else a miss. */
    highp vec3 planet_w145 = vec3((-1.0) + gl_FragCoord.x * 0.03125, (-1.0) + gl_FragCoord.y * 0.03125, 0.0);
    highp float planet_x146 = planet_w145.x;
    highp float planet_y147 = planet_w145.y;
    highp float planet_disc148 = 1.0 - (planet_x146 * planet_x146 + planet_y147 * planet_y147);
    highp float planet_sq149 = sqrt(max(planet_disc148, 0.0));
    highp float planet_z150 = 4.0 < planet_sq149 ? -planet_sq149 : planet_sq149;
    highp float planet_hit151 = planet_disc148 < 0.0 ? 0.0 : (4.0 + planet_sq149 < 0.0 ? 0.0 : 1.0);
    highp vec3 planet_P143 = vec3(planet_x146, planet_y147, planet_z150);
    highp float planet_nx152 = planet_P143.x / 1.0;
    highp float planet_ny153 = planet_P143.y / 1.0;
    highp float planet_nz154 = planet_P143.z / 1.0;
    highp vec3 planet_c144 = planet_color(planet_P143, ntime);
    highp vec3 planet_out9;
    if (planet_hit151 > 0.5) {
        /* Lambert: ambient + (1 - ambient) max(0, N . L) */
        planet_out9 = (planet_c144 * (0.15 + 0.85 * max(0.0, planet_nx152 * (-0.5773502691896258) + planet_ny153 * 0.5773502691896258 + planet_nz154 * 0.5773502691896258)));
    } else {
        planet_out9 = vec3(0.0, 0.0, 0.0);
    }
    planet_frag = vec4(planet_out9, 1.0);
}
