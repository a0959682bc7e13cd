/* texanim GLSL snippet ta (exact mode: the reference noise): generated, do not edit.
 * GLSL ES 3.00 or GLSL 3.30: paste at file scope, then call
 *   highp float ta_value(highp vec3 P, highp float ntime)  the texture value
 *   highp vec3  ta_color(highp vec3 P, highp float ntime)  its linear RGB colour
 * with ntime the normalised time in [0,1]. Every name starts with ta_; the
 * exposed parameters are uniforms the host sets. Needs highp floats. */

#if defined(GL_ES) && !defined(GL_FRAGMENT_PRECISION_HIGH)
#error "texanim needs highp floats in fragment shaders"
#endif

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float ta_perm0(highp float ta_v12)
{
    highp float ta_imod13 = ta_v12 - 289.0 * floor((ta_v12 + 0.5) / 289.0);
    highp float ta_mul14 = (34.0 * ta_imod13 + 10.0) * ta_imod13;
    return ta_mul14 - 289.0 * floor((ta_mul14 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float ta_fade1(highp float ta_t16)
{
    return ta_t16 * ta_t16 * ta_t16 * (ta_t16 * (ta_t16 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float ta_lerp2(highp float ta_t18, highp float ta_a19, highp float ta_b20)
{
    return ta_a19 + ta_t18 * (ta_b20 - ta_a19);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float ta_cell3(highp float ta_v22, highp float ta_sm23)
{
    highp float ta_add24 = floor(ta_v22) + ta_sm23;
    highp float ta_sub25 = ta_add24 - 289.0 * floor(ta_add24 * 0.0034602076124567475);
    highp float ta_sellt26 = ta_sub25 < 0.0 ? ta_sub25 + 289.0 : ta_sub25;
    return ta_sellt26 < 288.5 ? ta_sellt26 : ta_sellt26 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
highp float ta_grad4(highp float ta_h28, highp float ta_x29, highp float ta_y30, highp float ta_z31)
{
    highp float ta_imod32 = ta_h28 - 16.0 * floor((ta_h28 + 0.5) / 16.0);
    highp float ta_imod33 = ta_imod32 - 2.0 * floor((ta_imod32 + 0.5) / 2.0);
    highp float ta_sellt34 = ta_imod32 < 7.5 ? ta_x29 : ta_y30;
    highp float ta_floor35 = floor(ta_imod32 * 0.5);
    highp float ta_sellt36 = ta_imod32 < 3.5 ? ta_y30 : (ta_imod32 < 11.5 ? ta_z31 : (ta_imod33 < 0.5 ? ta_x29 : ta_z31));
    return (ta_imod33 < 0.5 ? ta_sellt34 : -ta_sellt34) + (ta_floor35 - 2.0 * floor((ta_floor35 + 0.5) / 2.0) < 0.5 ? ta_sellt36 : -ta_sellt36);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
highp float ta_snoise5(highp float ta_x38, highp float ta_y39, highp float ta_z40, highp float ta_sm41)
{
    highp float ta_sub42 = ta_z40 - floor(ta_z40);
    highp float ta_sub43 = ta_y39 - floor(ta_y39);
    highp float ta_fade44 = ta_fade1(ta_sub43);
    highp float ta_sub45 = ta_x38 - floor(ta_x38);
    highp float ta_fade46 = ta_fade1(ta_sub45);
    highp float ta_cell47 = ta_cell3(ta_x38, ta_sm41);
    highp float ta_cell48 = ta_cell3(ta_y39, ta_sm41);
    highp float ta_add49 = ta_perm0(ta_cell47) + ta_cell48;
    highp float ta_cell50 = ta_cell3(ta_z40, ta_sm41);
    highp float ta_add51 = ta_perm0(ta_add49) + ta_cell50;
    highp float ta_add52 = ta_perm0(ta_cell47 + 1.0) + ta_cell48;
    highp float ta_add53 = ta_perm0(ta_add52) + ta_cell50;
    highp float ta_sub54 = ta_sub45 - 1.0;
    highp float ta_add55 = ta_perm0(ta_add49 + 1.0) + ta_cell50;
    highp float ta_sub56 = ta_sub43 - 1.0;
    highp float ta_add57 = ta_perm0(ta_add52 + 1.0) + ta_cell50;
    highp float ta_sub58 = ta_sub42 - 1.0;
    highp float ta_lerp59 = ta_lerp2(ta_fade44, ta_lerp2(ta_fade46, ta_grad4(ta_perm0(ta_add51 + 1.0), ta_sub45, ta_sub43, ta_sub58), ta_grad4(ta_perm0(ta_add53 + 1.0), ta_sub54, ta_sub43, ta_sub58)), ta_lerp2(ta_fade46, ta_grad4(ta_perm0(ta_add55 + 1.0), ta_sub45, ta_sub56, ta_sub58), ta_grad4(ta_perm0(ta_add57 + 1.0), ta_sub54, ta_sub56, ta_sub58)));
    return 0.96 * ta_lerp2(ta_fade1(ta_sub42), ta_lerp2(ta_fade44, ta_lerp2(ta_fade46, ta_grad4(ta_perm0(ta_add51), ta_sub45, ta_sub43, ta_sub42), ta_grad4(ta_perm0(ta_add53), ta_sub54, ta_sub43, ta_sub42)), ta_lerp2(ta_fade46, ta_grad4(ta_perm0(ta_add55), ta_sub45, ta_sub56, ta_sub42), ta_grad4(ta_perm0(ta_add57), ta_sub54, ta_sub56, ta_sub42))), ta_lerp59);
}

/* sin(x): x less k pi/2 in three parts (k the nearest integer to x 2/pi), then the sine or cosine polynomial by k mod 4 */
highp float ta_sin6(highp float ta_x61)
{
    highp float ta_floor62 = floor(ta_x61 * 0.6366197466850281 + 0.5);
    highp float ta_sub63 = ta_floor62 - 4.0 * floor(ta_floor62 * 0.25);
    highp float ta_sub64 = ta_x61 - ta_floor62 * 1.5703125 - ta_floor62 * 0.0004837512969970703 - ta_floor62 * 7.549790126404332e-08;
    highp float ta_mul65 = ta_sub64 * ta_sub64;
    highp float ta_add66 = ta_sub64 + ta_sub64 * ta_mul65 * (ta_mul65 * (ta_mul65 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    highp float ta_add67 = 1.0 - ta_mul65 * 0.5 + ta_mul65 * ta_mul65 * (ta_mul65 * (ta_mul65 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return ta_sub63 < 0.5 ? ta_add66 : (ta_sub63 < 1.5 ? ta_add67 : (ta_sub63 < 2.5 ? -ta_add66 : -ta_add67));
}

/* cos(x) as sin(x) one quadrant on */
highp float ta_cos7(highp float ta_x69)
{
    highp float ta_floor70 = floor(ta_x69 * 0.6366197466850281 + 0.5);
    highp float ta_add71 = ta_floor70 + 1.0;
    highp float ta_sub72 = ta_add71 - 4.0 * floor(ta_add71 * 0.25);
    highp float ta_sub73 = ta_x69 - ta_floor70 * 1.5703125 - ta_floor70 * 0.0004837512969970703 - ta_floor70 * 7.549790126404332e-08;
    highp float ta_mul74 = ta_sub73 * ta_sub73;
    highp float ta_add75 = ta_sub73 + ta_sub73 * ta_mul74 * (ta_mul74 * (ta_mul74 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    highp float ta_add76 = 1.0 - ta_mul74 * 0.5 + ta_mul74 * ta_mul74 * (ta_mul74 * (ta_mul74 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return ta_sub72 < 0.5 ? ta_add75 : (ta_sub72 < 1.5 ? ta_add76 : (ta_sub72 < 2.5 ? -ta_add75 : -ta_add76));
}

/* exp(x): k the nearest integer to x / ln 2, the polynomial of x - k ln 2 (ln 2 in two parts) times 2^k built from the bits of k */
highp float ta_exp8(highp float ta_x78)
{
    highp float ta_min79 = min(max(ta_x78, (-87.0)), 88.0);
    highp float ta_floor80 = floor(ta_min79 * 1.4426950216293335 + 0.5);
    highp float ta_sub81 = ta_min79 - ta_floor80 * 0.693359375 - ta_floor80 * (-0.00021219444170128554);
    highp float ta_abs82 = abs(ta_floor80);
    highp float ta_floor83 = floor(ta_abs82);
    highp float ta_mul84 = (ta_sub81 * ta_sub81 * (((((0.00019875691214110702 * ta_sub81 + 0.001398199936375022) * ta_sub81 + 0.008333452045917511) * ta_sub81 + 0.04166579619050026) * ta_sub81 + 0.1666666567325592) * ta_sub81 + 0.5) + ta_sub81 + 1.0) * (ta_floor83 - 2.0 * floor(ta_floor83 * 0.5) < 0.5 ? 1.0 : (ta_floor80 < 0.0 ? 0.5 : 2.0));
    highp float ta_floor85 = floor(ta_abs82 * 0.5);
    highp float ta_floor86 = floor(ta_abs82 * 0.25);
    highp float ta_floor87 = floor(ta_abs82 * 0.125);
    highp float ta_mul88 = ta_mul84 * (ta_floor85 - 2.0 * floor(ta_floor85 * 0.5) < 0.5 ? 1.0 : (ta_floor80 < 0.0 ? 0.25 : 4.0)) * (ta_floor86 - 2.0 * floor(ta_floor86 * 0.5) < 0.5 ? 1.0 : (ta_floor80 < 0.0 ? 0.0625 : 16.0)) * (ta_floor87 - 2.0 * floor(ta_floor87 * 0.5) < 0.5 ? 1.0 : (ta_floor80 < 0.0 ? 0.00390625 : 256.0));
    highp float ta_floor89 = floor(ta_abs82 * 0.0625);
    highp float ta_floor90 = floor(ta_abs82 * 0.03125);
    highp float ta_floor91 = floor(ta_abs82 * 0.015625);
    return ta_mul88 * (ta_floor89 - 2.0 * floor(ta_floor89 * 0.5) < 0.5 ? 1.0 : (ta_floor80 < 0.0 ? 1.52587890625e-05 : 65536.0)) * (ta_floor90 - 2.0 * floor(ta_floor90 * 0.5) < 0.5 ? 1.0 : (ta_floor80 < 0.0 ? 2.3283064365386963e-10 : 4294967296.0)) * (ta_floor91 - 2.0 * floor(ta_floor91 * 0.5) < 0.5 ? 1.0 : (ta_floor80 < 0.0 ? 5.421010862427522e-20 : 1.8446744073709552e+19));
}

highp float ta_value(highp vec3 ta_P, highp float ntime)
{
    highp float ta_dot93 = ta_P.x * vec3(1.0, 0.0, 0.0).x + ta_P.y * vec3(1.0, 0.0, 0.0).y + ta_P.z * vec3(1.0, 0.0, 0.0).z;
    highp float ta_dot94 = ta_P.x * vec3(0.0, 1.0, 0.0).x + ta_P.y * vec3(0.0, 1.0, 0.0).y + ta_P.z * vec3(0.0, 1.0, 0.0).z;
    highp float ta_div95 = 1.0 / (1.0 + (ta_dot93 * ta_dot93 + ta_dot94 * ta_dot94) / 0.2025);
    highp float ta_exp96 = ta_exp8(0.3 * ntime * ta_div95);
    highp float ta_mul97 = 9.42477796076938 * ntime * ta_div95;
    highp float ta_cos98 = ta_cos7(ta_mul97);
    highp float ta_sin99 = ta_sin6(ta_mul97);
    highp vec3 ta_vadd100 = ta_P + (vec3(1.0, 0.0, 0.0) * (ta_exp96 * (ta_dot93 * ta_cos98 + ta_dot94 * ta_sin99) - ta_dot93) + vec3(0.0, 1.0, 0.0) * (ta_exp96 * (ta_dot94 * ta_cos98 - ta_dot93 * ta_sin99) - ta_dot94));
    highp vec3 ta_vadd101 = ta_vadd100 * 2.0 + vec3(0.0, 0.0, 0.37);
    highp vec3 ta_vscale102 = ta_vadd101 * 2.0;
    highp vec3 ta_vscale103 = ta_vadd101 * 4.0;
    highp float ta_add104 = abs(ta_snoise5(ta_vadd101.x, ta_vadd101.y, ta_vadd101.z, 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale102.x, ta_vscale102.y, ta_vscale102.z, 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale103.x, ta_vscale103.y, ta_vscale103.z, 2.0));
    highp vec3 ta_vscale105 = ta_vadd101 * 8.0;
    highp float ta_v9 = 0.5 + 0.5 * ta_sin6(min(max(6.0 * (ta_vadd100.x * vec3(1.0, 0.0, 0.0).x + ta_vadd100.y * vec3(1.0, 0.0, 0.0).y + ta_vadd100.z * vec3(1.0, 0.0, 0.0).z + 0.8 * (ta_add104 + 0.125 * abs(ta_snoise5(ta_vscale105.x, ta_vscale105.y, ta_vscale105.z, 3.0)))), (-1e+15)), 1e+15));
    return ta_v9;
}

highp vec3 ta_color(highp vec3 ta_P, highp float ntime)
{
    highp float ta_dot107 = ta_P.x * vec3(1.0, 0.0, 0.0).x + ta_P.y * vec3(1.0, 0.0, 0.0).y + ta_P.z * vec3(1.0, 0.0, 0.0).z;
    highp float ta_dot108 = ta_P.x * vec3(0.0, 1.0, 0.0).x + ta_P.y * vec3(0.0, 1.0, 0.0).y + ta_P.z * vec3(0.0, 1.0, 0.0).z;
    highp float ta_div109 = 1.0 / (1.0 + (ta_dot107 * ta_dot107 + ta_dot108 * ta_dot108) / 0.2025);
    highp float ta_exp110 = ta_exp8(0.3 * ntime * ta_div109);
    highp float ta_mul111 = 9.42477796076938 * ntime * ta_div109;
    highp float ta_cos112 = ta_cos7(ta_mul111);
    highp float ta_sin113 = ta_sin6(ta_mul111);
    highp vec3 ta_vadd114 = ta_P + (vec3(1.0, 0.0, 0.0) * (ta_exp110 * (ta_dot107 * ta_cos112 + ta_dot108 * ta_sin113) - ta_dot107) + vec3(0.0, 1.0, 0.0) * (ta_exp110 * (ta_dot108 * ta_cos112 - ta_dot107 * ta_sin113) - ta_dot108));
    highp vec3 ta_vadd115 = ta_vadd114 * 2.0 + vec3(0.0, 0.0, 0.37);
    highp vec3 ta_vscale116 = ta_vadd115 * 2.0;
    highp vec3 ta_vscale117 = ta_vadd115 * 4.0;
    highp float ta_add118 = abs(ta_snoise5(ta_vadd115.x, ta_vadd115.y, ta_vadd115.z, 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale116.x, ta_vscale116.y, ta_vscale116.z, 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale117.x, ta_vscale117.y, ta_vscale117.z, 2.0));
    highp vec3 ta_vscale119 = ta_vadd115 * 8.0;
    highp float ta_add120 = 0.5 + 0.5 * ta_sin6(min(max(6.0 * (ta_vadd114.x * vec3(1.0, 0.0, 0.0).x + ta_vadd114.y * vec3(1.0, 0.0, 0.0).y + ta_vadd114.z * vec3(1.0, 0.0, 0.0).z + 0.8 * (ta_add118 + 0.125 * abs(ta_snoise5(ta_vscale119.x, ta_vscale119.y, ta_vscale119.z, 3.0)))), (-1e+15)), 1e+15));
    highp float ta_mul121 = 4.0 * min(max(ta_add120, 0.0), 1.0);
    highp float ta_min122 = min(floor(ta_mul121), 3.0);
    highp vec3 ta_vsellt123 = ta_min122 < 2.0 ? vec3(0.0, 0.05, 0.15) : (ta_min122 < 3.0 ? vec3(0.0, 0.2, 0.4) : vec3(0.1, 0.45, 0.6));
    highp vec3 ta_vscale124 = ta_vsellt123 * (-0.5);
    highp vec3 ta_vsellt125 = ta_min122 < 2.0 ? (ta_min122 < 1.0 ? vec3(0.0, 0.05, 0.15) : vec3(0.0, 0.2, 0.4)) : (ta_min122 < 3.0 ? vec3(0.1, 0.45, 0.6) : vec3(0.6, 0.85, 0.9));
    highp vec3 ta_vsellt126 = ta_min122 < 2.0 ? (ta_min122 < 1.0 ? vec3(0.0, 0.2, 0.4) : vec3(0.1, 0.45, 0.6)) : (ta_min122 < 3.0 ? vec3(0.6, 0.85, 0.9) : vec3(0.95, 1.0, 1.0));
    highp vec3 ta_vsellt127 = ta_min122 < 2.0 ? (ta_min122 < 1.0 ? vec3(0.1, 0.45, 0.6) : vec3(0.6, 0.85, 0.9)) : vec3(0.95, 1.0, 1.0);
    highp float ta_sub128 = ta_mul121 - ta_min122;
    highp vec3 ta_vscale129 = ((ta_vscale124 + ta_vsellt125 * 1.5 + ta_vsellt126 * (-1.5) + ta_vsellt127 * 0.5) * ta_sub128 + (ta_vsellt123 + ta_vsellt125 * (-2.5) + ta_vsellt126 * 2.0 + ta_vsellt127 * (-0.5))) * ta_sub128;
    highp vec3 ta_rgb10 = (ta_vscale129 + (ta_vscale124 + ta_vsellt126 * 0.5)) * ta_sub128 + ta_vsellt125;
    return ta_rgb10;
}

