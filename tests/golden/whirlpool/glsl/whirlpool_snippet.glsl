/* texanim GLSL snippet whirlpool (exact mode: the reference noise): generated, do not edit.
 * GLSL ES 3.00 or GLSL 3.30: paste at file scope, then call
 *   highp float whirlpool_value(highp vec3 P, highp float ntime)  the texture value
 *   highp vec3  whirlpool_color(highp vec3 P, highp float ntime)  its linear RGB colour
 * with ntime the normalised time in [0,1]. Every name starts with whirlpool_; the
 * exposed parameters are uniforms the host sets. Needs highp floats. */

#if defined(GL_ES) && !defined(GL_FRAGMENT_PRECISION_HIGH)
#error "texanim needs highp floats in fragment shaders"
#endif

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float whirlpool_perm0(highp float whirlpool_v12)
{
    highp float whirlpool_imod13 = whirlpool_v12 - 289.0 * floor((whirlpool_v12 + 0.5) / 289.0);
    highp float whirlpool_mul14 = (34.0 * whirlpool_imod13 + 10.0) * whirlpool_imod13;
    return whirlpool_mul14 - 289.0 * floor((whirlpool_mul14 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float whirlpool_fade1(highp float whirlpool_t16)
{
    return whirlpool_t16 * whirlpool_t16 * whirlpool_t16 * (whirlpool_t16 * (whirlpool_t16 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float whirlpool_lerp2(highp float whirlpool_t18, highp float whirlpool_a19, highp float whirlpool_b20)
{
    return whirlpool_a19 + whirlpool_t18 * (whirlpool_b20 - whirlpool_a19);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float whirlpool_cell3(highp float whirlpool_v22, highp float whirlpool_sm23)
{
    highp float whirlpool_add24 = floor(whirlpool_v22) + whirlpool_sm23;
    highp float whirlpool_sub25 = whirlpool_add24 - 289.0 * floor(whirlpool_add24 * 0.0034602076124567475);
    highp float whirlpool_sellt26 = whirlpool_sub25 < 0.0 ? whirlpool_sub25 + 289.0 : whirlpool_sub25;
    return whirlpool_sellt26 < 288.5 ? whirlpool_sellt26 : whirlpool_sellt26 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
highp float whirlpool_grad4(highp float whirlpool_h28, highp float whirlpool_x29, highp float whirlpool_y30, highp float whirlpool_z31)
{
    highp float whirlpool_imod32 = whirlpool_h28 - 16.0 * floor((whirlpool_h28 + 0.5) / 16.0);
    highp float whirlpool_imod33 = whirlpool_imod32 - 2.0 * floor((whirlpool_imod32 + 0.5) / 2.0);
    highp float whirlpool_sellt34 = whirlpool_imod32 < 7.5 ? whirlpool_x29 : whirlpool_y30;
    highp float whirlpool_floor35 = floor(whirlpool_imod32 * 0.5);
    highp float whirlpool_sellt36 = whirlpool_imod32 < 3.5 ? whirlpool_y30 : (whirlpool_imod32 < 11.5 ? whirlpool_z31 : (whirlpool_imod33 < 0.5 ? whirlpool_x29 : whirlpool_z31));
    return (whirlpool_imod33 < 0.5 ? whirlpool_sellt34 : -whirlpool_sellt34) + (whirlpool_floor35 - 2.0 * floor((whirlpool_floor35 + 0.5) / 2.0) < 0.5 ? whirlpool_sellt36 : -whirlpool_sellt36);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
highp float whirlpool_snoise5(highp float whirlpool_x38, highp float whirlpool_y39, highp float whirlpool_z40, highp float whirlpool_sm41)
{
    highp float whirlpool_sub42 = whirlpool_z40 - floor(whirlpool_z40);
    highp float whirlpool_sub43 = whirlpool_y39 - floor(whirlpool_y39);
    highp float whirlpool_fade44 = whirlpool_fade1(whirlpool_sub43);
    highp float whirlpool_sub45 = whirlpool_x38 - floor(whirlpool_x38);
    highp float whirlpool_fade46 = whirlpool_fade1(whirlpool_sub45);
    highp float whirlpool_cell47 = whirlpool_cell3(whirlpool_x38, whirlpool_sm41);
    highp float whirlpool_cell48 = whirlpool_cell3(whirlpool_y39, whirlpool_sm41);
    highp float whirlpool_add49 = whirlpool_perm0(whirlpool_cell47) + whirlpool_cell48;
    highp float whirlpool_cell50 = whirlpool_cell3(whirlpool_z40, whirlpool_sm41);
    highp float whirlpool_add51 = whirlpool_perm0(whirlpool_add49) + whirlpool_cell50;
    highp float whirlpool_add52 = whirlpool_perm0(whirlpool_cell47 + 1.0) + whirlpool_cell48;
    highp float whirlpool_add53 = whirlpool_perm0(whirlpool_add52) + whirlpool_cell50;
    highp float whirlpool_sub54 = whirlpool_sub45 - 1.0;
    highp float whirlpool_add55 = whirlpool_perm0(whirlpool_add49 + 1.0) + whirlpool_cell50;
    highp float whirlpool_sub56 = whirlpool_sub43 - 1.0;
    highp float whirlpool_add57 = whirlpool_perm0(whirlpool_add52 + 1.0) + whirlpool_cell50;
    highp float whirlpool_sub58 = whirlpool_sub42 - 1.0;
    highp float whirlpool_lerp59 = whirlpool_lerp2(whirlpool_fade44, whirlpool_lerp2(whirlpool_fade46, whirlpool_grad4(whirlpool_perm0(whirlpool_add51 + 1.0), whirlpool_sub45, whirlpool_sub43, whirlpool_sub58), whirlpool_grad4(whirlpool_perm0(whirlpool_add53 + 1.0), whirlpool_sub54, whirlpool_sub43, whirlpool_sub58)), whirlpool_lerp2(whirlpool_fade46, whirlpool_grad4(whirlpool_perm0(whirlpool_add55 + 1.0), whirlpool_sub45, whirlpool_sub56, whirlpool_sub58), whirlpool_grad4(whirlpool_perm0(whirlpool_add57 + 1.0), whirlpool_sub54, whirlpool_sub56, whirlpool_sub58)));
    return 0.96 * whirlpool_lerp2(whirlpool_fade1(whirlpool_sub42), whirlpool_lerp2(whirlpool_fade44, whirlpool_lerp2(whirlpool_fade46, whirlpool_grad4(whirlpool_perm0(whirlpool_add51), whirlpool_sub45, whirlpool_sub43, whirlpool_sub42), whirlpool_grad4(whirlpool_perm0(whirlpool_add53), whirlpool_sub54, whirlpool_sub43, whirlpool_sub42)), whirlpool_lerp2(whirlpool_fade46, whirlpool_grad4(whirlpool_perm0(whirlpool_add55), whirlpool_sub45, whirlpool_sub56, whirlpool_sub42), whirlpool_grad4(whirlpool_perm0(whirlpool_add57), whirlpool_sub54, whirlpool_sub56, whirlpool_sub42))), whirlpool_lerp59);
}

/* sin(x): x less k pi/2 in three parts (k the nearest integer to x 2/pi), then the sine or cosine polynomial by k mod 4 */
highp float whirlpool_sin6(highp float whirlpool_x61)
{
    highp float whirlpool_floor62 = floor(whirlpool_x61 * 0.6366197466850281 + 0.5);
    highp float whirlpool_sub63 = whirlpool_floor62 - 4.0 * floor(whirlpool_floor62 * 0.25);
    highp float whirlpool_sub64 = whirlpool_x61 - whirlpool_floor62 * 1.5703125 - whirlpool_floor62 * 0.0004837512969970703 - whirlpool_floor62 * 7.549790126404332e-08;
    highp float whirlpool_mul65 = whirlpool_sub64 * whirlpool_sub64;
    highp float whirlpool_add66 = whirlpool_sub64 + whirlpool_sub64 * whirlpool_mul65 * (whirlpool_mul65 * (whirlpool_mul65 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    highp float whirlpool_add67 = 1.0 - whirlpool_mul65 * 0.5 + whirlpool_mul65 * whirlpool_mul65 * (whirlpool_mul65 * (whirlpool_mul65 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return whirlpool_sub63 < 0.5 ? whirlpool_add66 : (whirlpool_sub63 < 1.5 ? whirlpool_add67 : (whirlpool_sub63 < 2.5 ? -whirlpool_add66 : -whirlpool_add67));
}

/* cos(x) as sin(x) one quadrant on */
highp float whirlpool_cos7(highp float whirlpool_x69)
{
    highp float whirlpool_floor70 = floor(whirlpool_x69 * 0.6366197466850281 + 0.5);
    highp float whirlpool_add71 = whirlpool_floor70 + 1.0;
    highp float whirlpool_sub72 = whirlpool_add71 - 4.0 * floor(whirlpool_add71 * 0.25);
    highp float whirlpool_sub73 = whirlpool_x69 - whirlpool_floor70 * 1.5703125 - whirlpool_floor70 * 0.0004837512969970703 - whirlpool_floor70 * 7.549790126404332e-08;
    highp float whirlpool_mul74 = whirlpool_sub73 * whirlpool_sub73;
    highp float whirlpool_add75 = whirlpool_sub73 + whirlpool_sub73 * whirlpool_mul74 * (whirlpool_mul74 * (whirlpool_mul74 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    highp float whirlpool_add76 = 1.0 - whirlpool_mul74 * 0.5 + whirlpool_mul74 * whirlpool_mul74 * (whirlpool_mul74 * (whirlpool_mul74 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return whirlpool_sub72 < 0.5 ? whirlpool_add75 : (whirlpool_sub72 < 1.5 ? whirlpool_add76 : (whirlpool_sub72 < 2.5 ? -whirlpool_add75 : -whirlpool_add76));
}

/* exp(x): k the nearest integer to x / ln 2, the polynomial of x - k ln 2 (ln 2 in two parts) times 2^k built from the bits of k */
highp float whirlpool_exp8(highp float whirlpool_x78)
{
    highp float whirlpool_min79 = min(max(whirlpool_x78, (-87.0)), 88.0);
    highp float whirlpool_floor80 = floor(whirlpool_min79 * 1.4426950216293335 + 0.5);
    highp float whirlpool_sub81 = whirlpool_min79 - whirlpool_floor80 * 0.693359375 - whirlpool_floor80 * (-0.00021219444170128554);
    highp float whirlpool_abs82 = abs(whirlpool_floor80);
    highp float whirlpool_floor83 = floor(whirlpool_abs82);
    highp float whirlpool_mul84 = (whirlpool_sub81 * whirlpool_sub81 * (((((0.00019875691214110702 * whirlpool_sub81 + 0.001398199936375022) * whirlpool_sub81 + 0.008333452045917511) * whirlpool_sub81 + 0.04166579619050026) * whirlpool_sub81 + 0.1666666567325592) * whirlpool_sub81 + 0.5) + whirlpool_sub81 + 1.0) * (whirlpool_floor83 - 2.0 * floor(whirlpool_floor83 * 0.5) < 0.5 ? 1.0 : (whirlpool_floor80 < 0.0 ? 0.5 : 2.0));
    highp float whirlpool_floor85 = floor(whirlpool_abs82 * 0.5);
    highp float whirlpool_floor86 = floor(whirlpool_abs82 * 0.25);
    highp float whirlpool_floor87 = floor(whirlpool_abs82 * 0.125);
    highp float whirlpool_mul88 = whirlpool_mul84 * (whirlpool_floor85 - 2.0 * floor(whirlpool_floor85 * 0.5) < 0.5 ? 1.0 : (whirlpool_floor80 < 0.0 ? 0.25 : 4.0)) * (whirlpool_floor86 - 2.0 * floor(whirlpool_floor86 * 0.5) < 0.5 ? 1.0 : (whirlpool_floor80 < 0.0 ? 0.0625 : 16.0)) * (whirlpool_floor87 - 2.0 * floor(whirlpool_floor87 * 0.5) < 0.5 ? 1.0 : (whirlpool_floor80 < 0.0 ? 0.00390625 : 256.0));
    highp float whirlpool_floor89 = floor(whirlpool_abs82 * 0.0625);
    highp float whirlpool_floor90 = floor(whirlpool_abs82 * 0.03125);
    highp float whirlpool_floor91 = floor(whirlpool_abs82 * 0.015625);
    return whirlpool_mul88 * (whirlpool_floor89 - 2.0 * floor(whirlpool_floor89 * 0.5) < 0.5 ? 1.0 : (whirlpool_floor80 < 0.0 ? 1.52587890625e-05 : 65536.0)) * (whirlpool_floor90 - 2.0 * floor(whirlpool_floor90 * 0.5) < 0.5 ? 1.0 : (whirlpool_floor80 < 0.0 ? 2.3283064365386963e-10 : 4294967296.0)) * (whirlpool_floor91 - 2.0 * floor(whirlpool_floor91 * 0.5) < 0.5 ? 1.0 : (whirlpool_floor80 < 0.0 ? 5.421010862427522e-20 : 1.8446744073709552e+19));
}

highp float whirlpool_value(highp vec3 whirlpool_P, highp float ntime)
{
    highp float whirlpool_dot93 = whirlpool_P.x * vec3(1.0, 0.0, 0.0).x + whirlpool_P.y * vec3(1.0, 0.0, 0.0).y + whirlpool_P.z * vec3(1.0, 0.0, 0.0).z;
    highp float whirlpool_dot94 = whirlpool_P.x * vec3(0.0, 1.0, 0.0).x + whirlpool_P.y * vec3(0.0, 1.0, 0.0).y + whirlpool_P.z * vec3(0.0, 1.0, 0.0).z;
    highp float whirlpool_div95 = 1.0 / (1.0 + (whirlpool_dot93 * whirlpool_dot93 + whirlpool_dot94 * whirlpool_dot94) / 0.2025);
    highp float whirlpool_exp96 = whirlpool_exp8(0.3 * ntime * whirlpool_div95);
    highp float whirlpool_mul97 = 9.42477796076938 * ntime * whirlpool_div95;
    highp float whirlpool_cos98 = whirlpool_cos7(whirlpool_mul97);
    highp float whirlpool_sin99 = whirlpool_sin6(whirlpool_mul97);
    highp vec3 whirlpool_vadd100 = whirlpool_P + (vec3(1.0, 0.0, 0.0) * (whirlpool_exp96 * (whirlpool_dot93 * whirlpool_cos98 + whirlpool_dot94 * whirlpool_sin99) - whirlpool_dot93) + vec3(0.0, 1.0, 0.0) * (whirlpool_exp96 * (whirlpool_dot94 * whirlpool_cos98 - whirlpool_dot93 * whirlpool_sin99) - whirlpool_dot94));
    highp vec3 whirlpool_vadd101 = whirlpool_vadd100 * 2.0 + vec3(0.0, 0.0, 0.37);
    highp vec3 whirlpool_vscale102 = whirlpool_vadd101 * 2.0;
    highp vec3 whirlpool_vscale103 = whirlpool_vadd101 * 4.0;
    highp float whirlpool_add104 = abs(whirlpool_snoise5(whirlpool_vadd101.x, whirlpool_vadd101.y, whirlpool_vadd101.z, 0.0)) + 0.5 * abs(whirlpool_snoise5(whirlpool_vscale102.x, whirlpool_vscale102.y, whirlpool_vscale102.z, 1.0)) + 0.25 * abs(whirlpool_snoise5(whirlpool_vscale103.x, whirlpool_vscale103.y, whirlpool_vscale103.z, 2.0));
    highp vec3 whirlpool_vscale105 = whirlpool_vadd101 * 8.0;
    highp float whirlpool_v9 = 0.5 + 0.5 * whirlpool_sin6(min(max(6.0 * (whirlpool_vadd100.x * vec3(1.0, 0.0, 0.0).x + whirlpool_vadd100.y * vec3(1.0, 0.0, 0.0).y + whirlpool_vadd100.z * vec3(1.0, 0.0, 0.0).z + 0.8 * (whirlpool_add104 + 0.125 * abs(whirlpool_snoise5(whirlpool_vscale105.x, whirlpool_vscale105.y, whirlpool_vscale105.z, 3.0)))), (-1e+15)), 1e+15));
    return whirlpool_v9;
}

highp vec3 whirlpool_color(highp vec3 whirlpool_P, highp float ntime)
{
    highp float whirlpool_dot107 = whirlpool_P.x * vec3(1.0, 0.0, 0.0).x + whirlpool_P.y * vec3(1.0, 0.0, 0.0).y + whirlpool_P.z * vec3(1.0, 0.0, 0.0).z;
    highp float whirlpool_dot108 = whirlpool_P.x * vec3(0.0, 1.0, 0.0).x + whirlpool_P.y * vec3(0.0, 1.0, 0.0).y + whirlpool_P.z * vec3(0.0, 1.0, 0.0).z;
    highp float whirlpool_div109 = 1.0 / (1.0 + (whirlpool_dot107 * whirlpool_dot107 + whirlpool_dot108 * whirlpool_dot108) / 0.2025);
    highp float whirlpool_exp110 = whirlpool_exp8(0.3 * ntime * whirlpool_div109);
    highp float whirlpool_mul111 = 9.42477796076938 * ntime * whirlpool_div109;
    highp float whirlpool_cos112 = whirlpool_cos7(whirlpool_mul111);
    highp float whirlpool_sin113 = whirlpool_sin6(whirlpool_mul111);
    highp vec3 whirlpool_vadd114 = whirlpool_P + (vec3(1.0, 0.0, 0.0) * (whirlpool_exp110 * (whirlpool_dot107 * whirlpool_cos112 + whirlpool_dot108 * whirlpool_sin113) - whirlpool_dot107) + vec3(0.0, 1.0, 0.0) * (whirlpool_exp110 * (whirlpool_dot108 * whirlpool_cos112 - whirlpool_dot107 * whirlpool_sin113) - whirlpool_dot108));
    highp vec3 whirlpool_vadd115 = whirlpool_vadd114 * 2.0 + vec3(0.0, 0.0, 0.37);
    highp vec3 whirlpool_vscale116 = whirlpool_vadd115 * 2.0;
    highp vec3 whirlpool_vscale117 = whirlpool_vadd115 * 4.0;
    highp float whirlpool_add118 = abs(whirlpool_snoise5(whirlpool_vadd115.x, whirlpool_vadd115.y, whirlpool_vadd115.z, 0.0)) + 0.5 * abs(whirlpool_snoise5(whirlpool_vscale116.x, whirlpool_vscale116.y, whirlpool_vscale116.z, 1.0)) + 0.25 * abs(whirlpool_snoise5(whirlpool_vscale117.x, whirlpool_vscale117.y, whirlpool_vscale117.z, 2.0));
    highp vec3 whirlpool_vscale119 = whirlpool_vadd115 * 8.0;
    highp float whirlpool_add120 = 0.5 + 0.5 * whirlpool_sin6(min(max(6.0 * (whirlpool_vadd114.x * vec3(1.0, 0.0, 0.0).x + whirlpool_vadd114.y * vec3(1.0, 0.0, 0.0).y + whirlpool_vadd114.z * vec3(1.0, 0.0, 0.0).z + 0.8 * (whirlpool_add118 + 0.125 * abs(whirlpool_snoise5(whirlpool_vscale119.x, whirlpool_vscale119.y, whirlpool_vscale119.z, 3.0)))), (-1e+15)), 1e+15));
    highp float whirlpool_mul121 = 4.0 * min(max(whirlpool_add120, 0.0), 1.0);
    highp float whirlpool_min122 = min(floor(whirlpool_mul121), 3.0);
    highp vec3 whirlpool_vsellt123 = whirlpool_min122 < 2.0 ? vec3(0.0, 0.05, 0.15) : (whirlpool_min122 < 3.0 ? vec3(0.0, 0.2, 0.4) : vec3(0.1, 0.45, 0.6));
    highp vec3 whirlpool_vscale124 = whirlpool_vsellt123 * (-0.5);
    highp vec3 whirlpool_vsellt125 = whirlpool_min122 < 2.0 ? (whirlpool_min122 < 1.0 ? vec3(0.0, 0.05, 0.15) : vec3(0.0, 0.2, 0.4)) : (whirlpool_min122 < 3.0 ? vec3(0.1, 0.45, 0.6) : vec3(0.6, 0.85, 0.9));
    highp vec3 whirlpool_vsellt126 = whirlpool_min122 < 2.0 ? (whirlpool_min122 < 1.0 ? vec3(0.0, 0.2, 0.4) : vec3(0.1, 0.45, 0.6)) : (whirlpool_min122 < 3.0 ? vec3(0.6, 0.85, 0.9) : vec3(0.95, 1.0, 1.0));
    highp vec3 whirlpool_vsellt127 = whirlpool_min122 < 2.0 ? (whirlpool_min122 < 1.0 ? vec3(0.1, 0.45, 0.6) : vec3(0.6, 0.85, 0.9)) : vec3(0.95, 1.0, 1.0);
    highp float whirlpool_sub128 = whirlpool_mul121 - whirlpool_min122;
    highp vec3 whirlpool_vscale129 = ((whirlpool_vscale124 + whirlpool_vsellt125 * 1.5 + whirlpool_vsellt126 * (-1.5) + whirlpool_vsellt127 * 0.5) * whirlpool_sub128 + (whirlpool_vsellt123 + whirlpool_vsellt125 * (-2.5) + whirlpool_vsellt126 * 2.0 + whirlpool_vsellt127 * (-0.5))) * whirlpool_sub128;
    highp vec3 whirlpool_rgb10 = (whirlpool_vscale129 + (whirlpool_vscale124 + whirlpool_vsellt126 * 0.5)) * whirlpool_sub128 + whirlpool_vsellt125;
    return whirlpool_rgb10;
}

