#version 300 es
/* texanim fragment shader ta (exact mode: the reference noise): generated, do not edit.
 * Draws the scene's view at 64 x 64 pixels (gl_FragCoord) in linear RGB,
 * as texanim render does; set the uniform ntime (frame i of 4: ntime = i / (N - 1)). */
precision highp float;
precision highp int;
#if defined(GL_ES) && !defined(GL_FRAGMENT_PRECISION_HIGH)
#error "texanim needs highp floats in fragment shaders"
#endif

uniform highp float ntime;
out highp vec4 ta_frag;

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float ta_perm0(highp float ta_v10)
{
    highp float ta_imod11 = ta_v10 - 289.0 * floor((ta_v10 + 0.5) / 289.0);
    highp float ta_mul12 = (34.0 * ta_imod11 + 10.0) * ta_imod11;
    return ta_mul12 - 289.0 * floor((ta_mul12 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float ta_fade1(highp float ta_t14)
{
    return ta_t14 * ta_t14 * ta_t14 * (ta_t14 * (ta_t14 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float ta_lerp2(highp float ta_t16, highp float ta_a17, highp float ta_b18)
{
    return ta_a17 + ta_t16 * (ta_b18 - ta_a17);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float ta_cell3(highp float ta_v20, highp float ta_sm21)
{
    highp float ta_add22 = floor(ta_v20) + ta_sm21;
    highp float ta_sub23 = ta_add22 - 289.0 * floor(ta_add22 * 0.0034602076124567475);
    highp float ta_sellt24 = ta_sub23 < 0.0 ? ta_sub23 + 289.0 : ta_sub23;
    return ta_sellt24 < 288.5 ? ta_sellt24 : ta_sellt24 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
highp float ta_grad4(highp float ta_h26, highp float ta_x27, highp float ta_y28, highp float ta_z29)
{
    highp float ta_imod30 = ta_h26 - 16.0 * floor((ta_h26 + 0.5) / 16.0);
    highp float ta_imod31 = ta_imod30 - 2.0 * floor((ta_imod30 + 0.5) / 2.0);
    highp float ta_sellt32 = ta_imod30 < 7.5 ? ta_x27 : ta_y28;
    highp float ta_floor33 = floor(ta_imod30 * 0.5);
    highp float ta_sellt34 = ta_imod30 < 3.5 ? ta_y28 : (ta_imod30 < 11.5 ? ta_z29 : (ta_imod31 < 0.5 ? ta_x27 : ta_z29));
    return (ta_imod31 < 0.5 ? ta_sellt32 : -ta_sellt32) + (ta_floor33 - 2.0 * floor((ta_floor33 + 0.5) / 2.0) < 0.5 ? ta_sellt34 : -ta_sellt34);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
highp float ta_snoise5(highp float ta_x36, highp float ta_y37, highp float ta_z38, highp float ta_sm39)
{
    highp float ta_sub40 = ta_z38 - floor(ta_z38);
    highp float ta_sub41 = ta_y37 - floor(ta_y37);
    highp float ta_fade42 = ta_fade1(ta_sub41);
    highp float ta_sub43 = ta_x36 - floor(ta_x36);
    highp float ta_fade44 = ta_fade1(ta_sub43);
    highp float ta_cell45 = ta_cell3(ta_x36, ta_sm39);
    highp float ta_cell46 = ta_cell3(ta_y37, ta_sm39);
    highp float ta_add47 = ta_perm0(ta_cell45) + ta_cell46;
    highp float ta_cell48 = ta_cell3(ta_z38, ta_sm39);
    highp float ta_add49 = ta_perm0(ta_add47) + ta_cell48;
    highp float ta_add50 = ta_perm0(ta_cell45 + 1.0) + ta_cell46;
    highp float ta_add51 = ta_perm0(ta_add50) + ta_cell48;
    highp float ta_sub52 = ta_sub43 - 1.0;
    highp float ta_add53 = ta_perm0(ta_add47 + 1.0) + ta_cell48;
    highp float ta_sub54 = ta_sub41 - 1.0;
    highp float ta_add55 = ta_perm0(ta_add50 + 1.0) + ta_cell48;
    highp float ta_sub56 = ta_sub40 - 1.0;
    highp float ta_lerp57 = ta_lerp2(ta_fade42, ta_lerp2(ta_fade44, ta_grad4(ta_perm0(ta_add49 + 1.0), ta_sub43, ta_sub41, ta_sub56), ta_grad4(ta_perm0(ta_add51 + 1.0), ta_sub52, ta_sub41, ta_sub56)), ta_lerp2(ta_fade44, ta_grad4(ta_perm0(ta_add53 + 1.0), ta_sub43, ta_sub54, ta_sub56), ta_grad4(ta_perm0(ta_add55 + 1.0), ta_sub52, ta_sub54, ta_sub56)));
    return 0.96 * ta_lerp2(ta_fade1(ta_sub40), ta_lerp2(ta_fade42, ta_lerp2(ta_fade44, ta_grad4(ta_perm0(ta_add49), ta_sub43, ta_sub41, ta_sub40), ta_grad4(ta_perm0(ta_add51), ta_sub52, ta_sub41, ta_sub40)), ta_lerp2(ta_fade44, ta_grad4(ta_perm0(ta_add53), ta_sub43, ta_sub54, ta_sub40), ta_grad4(ta_perm0(ta_add55), ta_sub52, ta_sub54, ta_sub40))), ta_lerp57);
}

/* pow(x, y) = 2^(y log2 x): x = m 2^e exactly (m in [sqrt 1/2, sqrt 2]), y e in exact parts, log2 m by the atanh series, 2^w by a polynomial */
highp float ta_pow6(highp float ta_x59, highp float ta_y60)
{
    highp float ta_floor61 = floor(ta_y60);
    highp float ta_mul62 = floor(ta_y60 * 256.0 + 0.5) * 0.00390625;
    highp float ta_abs63 = abs(ta_x59);
    highp float ta_sellt64 = ta_abs63 < 1.8446744073709552e+19 ? ta_abs63 : ta_abs63 * 5.421010862427522e-20;
    highp float ta_sellt65 = ta_sellt64 < 4294967296.0 ? ta_sellt64 : ta_sellt64 * 2.3283064365386963e-10;
    highp float ta_sellt66 = ta_sellt65 < 65536.0 ? ta_sellt65 : ta_sellt65 * 1.52587890625e-05;
    highp float ta_sellt67 = ta_sellt66 < 256.0 ? ta_sellt66 : ta_sellt66 * 0.00390625;
    highp float ta_sellt68 = ta_sellt67 < 16.0 ? ta_sellt67 : ta_sellt67 * 0.0625;
    highp float ta_sellt69 = ta_sellt68 < 4.0 ? ta_sellt68 : ta_sellt68 * 0.25;
    highp float ta_sellt70 = ta_sellt69 < 2.0 ? ta_sellt69 : ta_sellt69 * 0.5;
    highp float ta_sellt71 = ta_sellt70 < 1.0842021724855044e-19 ? ta_sellt70 * 1.8446744073709552e+19 : ta_sellt70;
    highp float ta_sellt72 = ta_sellt71 < 1.0842021724855044e-19 ? ta_sellt71 * 1.8446744073709552e+19 : ta_sellt71;
    highp float ta_sellt73 = ta_sellt72 < 4.656612873077393e-10 ? ta_sellt72 * 4294967296.0 : ta_sellt72;
    highp float ta_sellt74 = ta_sellt73 < 3.0517578125e-05 ? ta_sellt73 * 65536.0 : ta_sellt73;
    highp float ta_sellt75 = ta_sellt74 < 0.0078125 ? ta_sellt74 * 256.0 : ta_sellt74;
    highp float ta_sellt76 = ta_sellt75 < 0.125 ? ta_sellt75 * 16.0 : ta_sellt75;
    highp float ta_sellt77 = ta_sellt76 < 0.5 ? ta_sellt76 * 4.0 : ta_sellt76;
    highp float ta_sellt78 = ta_sellt77 < 1.0 ? ta_sellt77 * 2.0 : ta_sellt77;
    highp float ta_sellt79 = ta_abs63 < 1.8446744073709552e+19 ? 0.0 : 64.0;
    highp float ta_sellt80 = ta_sellt64 < 4294967296.0 ? ta_sellt79 : ta_sellt79 + 32.0;
    highp float ta_sellt81 = ta_sellt65 < 65536.0 ? ta_sellt80 : ta_sellt80 + 16.0;
    highp float ta_sellt82 = ta_sellt66 < 256.0 ? ta_sellt81 : ta_sellt81 + 8.0;
    highp float ta_sellt83 = ta_sellt67 < 16.0 ? ta_sellt82 : ta_sellt82 + 4.0;
    highp float ta_sellt84 = ta_sellt68 < 4.0 ? ta_sellt83 : ta_sellt83 + 2.0;
    highp float ta_sellt85 = ta_sellt69 < 2.0 ? ta_sellt84 : ta_sellt84 + 1.0;
    highp float ta_sellt86 = ta_sellt70 < 1.0842021724855044e-19 ? ta_sellt85 - 64.0 : ta_sellt85;
    highp float ta_sellt87 = ta_sellt71 < 1.0842021724855044e-19 ? ta_sellt86 - 64.0 : ta_sellt86;
    highp float ta_sellt88 = ta_sellt72 < 4.656612873077393e-10 ? ta_sellt87 - 32.0 : ta_sellt87;
    highp float ta_sellt89 = ta_sellt73 < 3.0517578125e-05 ? ta_sellt88 - 16.0 : ta_sellt88;
    highp float ta_sellt90 = ta_sellt74 < 0.0078125 ? ta_sellt89 - 8.0 : ta_sellt89;
    highp float ta_sellt91 = ta_sellt75 < 0.125 ? ta_sellt90 - 4.0 : ta_sellt90;
    highp float ta_sellt92 = ta_sellt76 < 0.5 ? ta_sellt91 - 2.0 : ta_sellt91;
    highp float ta_sellt93 = ta_sellt77 < 1.0 ? ta_sellt92 - 1.0 : ta_sellt92;
    highp float ta_sellt94 = 0.0 < ta_abs63 ? (1.4142135381698608 < ta_sellt78 ? ta_sellt93 + 1.0 : ta_sellt93) : (-1000.0);
    highp float ta_mul95 = ta_mul62 * ta_sellt94;
    highp float ta_floor96 = floor(ta_mul95);
    highp float ta_sellt97 = 0.0 < ta_abs63 ? (1.4142135381698608 < ta_sellt78 ? ta_sellt78 * 0.5 : ta_sellt78) : 1.0;
    highp float ta_div98 = (ta_sellt97 - 1.0) / (ta_sellt97 + 1.0);
    highp float ta_mul99 = ta_div98 * ta_div98;
    highp float ta_mul100 = ta_y60 * ((ta_div98 + ta_div98 * ta_mul99 * (((0.1111111119389534 * ta_mul99 + 0.1428571492433548) * ta_mul99 + 0.20000000298023224) * ta_mul99 + 0.3333333432674408)) * 2.885390043258667);
    highp float ta_floor101 = floor(ta_mul100 + 0.5);
    highp float ta_add102 = ta_mul95 - ta_floor96 + (ta_y60 - ta_mul62) * ta_sellt94 + (ta_mul100 - ta_floor101);
    highp float ta_floor103 = floor(ta_add102 + 0.5);
    highp float ta_sub104 = ta_add102 - ta_floor103;
    highp float ta_min105 = min(max(ta_floor103 + ta_floor96 + ta_floor101, (-151.0)), 129.0);
    highp float ta_mul106 = (((((((1.5252733646775596e-05 * ta_sub104 + 0.0001540352968731895) * ta_sub104 + 0.0013333557872101665) * ta_sub104 + 0.009618128649890423) * ta_sub104 + 0.05550410971045494) * ta_sub104 + 0.24022650718688965) * ta_sub104 + 0.6931471824645996) * ta_sub104 + 1.0) * (127.0 < ta_min105 ? (128.0 < ta_min105 ? 4.0 : 2.0) : 1.0);
    highp float ta_min107 = min(ta_min105, 127.0);
    highp float ta_abs108 = abs(ta_min107);
    highp float ta_floor109 = floor(ta_abs108);
    highp float ta_floor110 = floor(ta_abs108 * 0.5);
    highp float ta_floor111 = floor(ta_abs108 * 0.25);
    highp float ta_mul112 = ta_mul106 * (ta_floor109 - 2.0 * floor(ta_floor109 * 0.5) < 0.5 ? 1.0 : (ta_min107 < 0.0 ? 0.5 : 2.0)) * (ta_floor110 - 2.0 * floor(ta_floor110 * 0.5) < 0.5 ? 1.0 : (ta_min107 < 0.0 ? 0.25 : 4.0)) * (ta_floor111 - 2.0 * floor(ta_floor111 * 0.5) < 0.5 ? 1.0 : (ta_min107 < 0.0 ? 0.0625 : 16.0));
    highp float ta_floor113 = floor(ta_abs108 * 0.125);
    highp float ta_floor114 = floor(ta_abs108 * 0.0625);
    highp float ta_floor115 = floor(ta_abs108 * 0.03125);
    highp float ta_mul116 = ta_mul112 * (ta_floor113 - 2.0 * floor(ta_floor113 * 0.5) < 0.5 ? 1.0 : (ta_min107 < 0.0 ? 0.00390625 : 256.0)) * (ta_floor114 - 2.0 * floor(ta_floor114 * 0.5) < 0.5 ? 1.0 : (ta_min107 < 0.0 ? 1.52587890625e-05 : 65536.0)) * (ta_floor115 - 2.0 * floor(ta_floor115 * 0.5) < 0.5 ? 1.0 : (ta_min107 < 0.0 ? 2.3283064365386963e-10 : 4294967296.0));
    highp float ta_floor117 = floor(ta_abs108 * 0.015625);
    highp float ta_floor118 = floor(ta_abs108 * 0.0078125);
    highp float ta_mul119 = ta_mul116 * (ta_floor117 - 2.0 * floor(ta_floor117 * 0.5) < 0.5 ? 1.0 : (ta_min107 < 0.0 ? 5.421010862427522e-20 : 1.8446744073709552e+19)) * (ta_floor118 - 2.0 * floor(ta_floor118 * 0.5) < 0.5 ? 1.0 : (ta_min107 < 0.0 ? 2.938735877055719e-39 : 1.0));
    return ta_x59 < 0.0 ? ((ta_floor61 < ta_y60 ? 0.0 : ta_floor61 - 2.0 * floor(ta_floor61 * 0.5)) < 0.5 ? ta_mul119 : -ta_mul119) : ta_mul119;
}

highp vec3 ta_color(highp vec3 ta_P, highp float ntime)
{
    highp float ta_clamp121 = min(max(ntime, 0.0), 1.0);
    highp vec3 ta_vadd122 = ta_P * 1.5 + vec3(0.3, 0.1, 0.7);
    highp float ta_add123 = 0.5 + 0.2 * ta_clamp121;
    highp vec3 ta_vscale124 = ta_vadd122 * 2.0;
    highp float ta_mul125 = ta_add123 * ta_add123;
    highp vec3 ta_vscale126 = ta_vadd122 * 4.0;
    highp float ta_add127 = ta_snoise5(ta_vadd122.x, ta_vadd122.y, ta_vadd122.z, 0.0) + ta_add123 * ta_snoise5(ta_vscale124.x, ta_vscale124.y, ta_vscale124.z, 1.0) + ta_mul125 * ta_snoise5(ta_vscale126.x, ta_vscale126.y, ta_vscale126.z, 2.0);
    highp float ta_mul128 = ta_mul125 * ta_add123;
    highp vec3 ta_vscale129 = ta_vadd122 * 8.0;
    highp float ta_mul130 = ta_mul128 * ta_add123;
    highp vec3 ta_vscale131 = ta_vadd122 * 16.0;
    highp float ta_mul132 = ta_mul130 * ta_add123;
    highp vec3 ta_vscale133 = ta_vadd122 * 32.0;
    highp float ta_add134 = ta_add127 + ta_mul128 * ta_snoise5(ta_vscale129.x, ta_vscale129.y, ta_vscale129.z, 3.0) + ta_mul130 * ta_snoise5(ta_vscale131.x, ta_vscale131.y, ta_vscale131.z, 4.0) + ta_mul132 * ta_snoise5(ta_vscale133.x, ta_vscale133.y, ta_vscale133.z, 5.0);
    highp float ta_mul135 = ta_mul132 * ta_add123;
    highp vec3 ta_vscale136 = ta_vadd122 * 64.0;
    highp vec3 ta_vscale137 = ta_vadd122 * 128.0;
    highp float ta_mul138 = 0.5 * (2.5 + (-1.25) * ta_pow6(ta_clamp121, 2.0)) * (ta_add134 + ta_mul135 * ta_snoise5(ta_vscale136.x, ta_vscale136.y, ta_vscale136.z, 6.0) + ta_mul135 * ta_add123 * ta_snoise5(ta_vscale137.x, ta_vscale137.y, ta_vscale137.z, 7.0));
    highp float ta_mul139 = 8.0 * min(max(0.5 + ta_mul138, 0.0), 1.0);
    highp float ta_min140 = min(floor(ta_mul139), 7.0);
    highp vec3 ta_vsellt141 = ta_min140 < 4.0 ? (ta_min140 < 2.0 ? (ta_min140 < 1.0 ? vec3(0.01, 0.02, 0.15) : vec3(0.01, 0.06, 0.3)) : (ta_min140 < 3.0 ? vec3(0.02, 0.15, 0.45) : vec3(0.08, 0.35, 0.6))) : (ta_min140 < 6.0 ? (ta_min140 < 5.0 ? vec3(0.76, 0.7, 0.45) : vec3(0.15, 0.45, 0.1)) : (ta_min140 < 7.0 ? vec3(0.05, 0.28, 0.05) : vec3(0.4, 0.3, 0.2)));
    highp vec3 ta_rgb8 = (ta_vsellt141 * (-1.0) + (ta_min140 < 4.0 ? (ta_min140 < 2.0 ? (ta_min140 < 1.0 ? vec3(0.01, 0.06, 0.3) : vec3(0.02, 0.15, 0.45)) : (ta_min140 < 3.0 ? vec3(0.08, 0.35, 0.6) : vec3(0.76, 0.7, 0.45))) : (ta_min140 < 6.0 ? (ta_min140 < 5.0 ? vec3(0.15, 0.45, 0.1) : vec3(0.05, 0.28, 0.05)) : (ta_min140 < 7.0 ? vec3(0.4, 0.3, 0.2) : vec3(0.95, 0.95, 0.95))))) * (ta_mul139 - ta_min140) + ta_vsellt141;
    return ta_rgb8;
}

void main()
{
    /* The reference camera: orthographic, down -z from z = 4 onto the sphere of radius 1.
     * b^2 - c = r^2 - x^2 - y^2; the nearer root oz - sqrt if it is not
     * behind the origin, else the farther oz + sqrt, else a miss. */
    highp vec3 ta_w145 = vec3((-1.0) + gl_FragCoord.x * 0.03125, (-1.0) + gl_FragCoord.y * 0.03125, 0.0);
    highp float ta_x146 = ta_w145.x;
    highp float ta_y147 = ta_w145.y;
    highp float ta_disc148 = 1.0 - (ta_x146 * ta_x146 + ta_y147 * ta_y147);
    highp float ta_sq149 = sqrt(max(ta_disc148, 0.0));
    highp float ta_z150 = 4.0 < ta_sq149 ? -ta_sq149 : ta_sq149;
    highp float ta_hit151 = ta_disc148 < 0.0 ? 0.0 : (4.0 + ta_sq149 < 0.0 ? 0.0 : 1.0);
    highp vec3 ta_P143 = vec3(ta_x146, ta_y147, ta_z150);
    highp float ta_nx152 = ta_P143.x / 1.0;
    highp float ta_ny153 = ta_P143.y / 1.0;
    highp float ta_nz154 = ta_P143.z / 1.0;
    highp vec3 ta_c144 = ta_color(ta_P143, ntime);
    highp vec3 ta_out9;
    if (ta_hit151 > 0.5) {
        /* Lambert: ambient + (1 - ambient) max(0, N . L) */
        ta_out9 = (ta_c144 * (0.15 + 0.85 * max(0.0, ta_nx152 * (-0.5773502691896258) + ta_ny153 * 0.5773502691896258 + ta_nz154 * 0.5773502691896258)));
    } else {
        ta_out9 = vec3(0.0, 0.0, 0.0);
    }
    ta_frag = vec4(ta_out9, 1.0);
}
