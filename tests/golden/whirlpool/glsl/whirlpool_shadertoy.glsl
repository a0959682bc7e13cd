/* texanim Shadertoy form ta (exact mode: the reference noise): generated, do not edit.
 * Paste into Shadertoy's Image tab as it is. The scene's 64 x 64 view is
 * fitted to iResolution; frame i of 4 shows from iTime = i / 24 s, the last
 * one held after the end.
 * Colour is sRGB-encoded, as the 8-bit PNGs of texanim render. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float ta_perm0(highp float ta_v17)
{
    highp float ta_imod18 = ta_v17 - 289.0 * floor((ta_v17 + 0.5) / 289.0);
    highp float ta_mul19 = (34.0 * ta_imod18 + 10.0) * ta_imod18;
    return ta_mul19 - 289.0 * floor((ta_mul19 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float ta_fade1(highp float ta_t21)
{
    return ta_t21 * ta_t21 * ta_t21 * (ta_t21 * (ta_t21 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float ta_lerp2(highp float ta_t23, highp float ta_a24, highp float ta_b25)
{
    return ta_a24 + ta_t23 * (ta_b25 - ta_a24);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float ta_cell3(highp float ta_v27, highp float ta_sm28)
{
    highp float ta_add29 = floor(ta_v27) + ta_sm28;
    highp float ta_sub30 = ta_add29 - 289.0 * floor(ta_add29 * 0.0034602076124567475);
    highp float ta_sellt31 = ta_sub30 < 0.0 ? ta_sub30 + 289.0 : ta_sub30;
    return ta_sellt31 < 288.5 ? ta_sellt31 : ta_sellt31 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
highp float ta_grad4(highp float ta_h33, highp float ta_x34, highp float ta_y35, highp float ta_z36)
{
    highp float ta_imod37 = ta_h33 - 16.0 * floor((ta_h33 + 0.5) / 16.0);
    highp float ta_imod38 = ta_imod37 - 2.0 * floor((ta_imod37 + 0.5) / 2.0);
    highp float ta_sellt39 = ta_imod37 < 7.5 ? ta_x34 : ta_y35;
    highp float ta_floor40 = floor(ta_imod37 * 0.5);
    highp float ta_sellt41 = ta_imod37 < 3.5 ? ta_y35 : (ta_imod37 < 11.5 ? ta_z36 : (ta_imod38 < 0.5 ? ta_x34 : ta_z36));
    return (ta_imod38 < 0.5 ? ta_sellt39 : -ta_sellt39) + (ta_floor40 - 2.0 * floor((ta_floor40 + 0.5) / 2.0) < 0.5 ? ta_sellt41 : -ta_sellt41);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
highp float ta_snoise5(highp float ta_x43, highp float ta_y44, highp float ta_z45, highp float ta_sm46)
{
    highp float ta_sub47 = ta_z45 - floor(ta_z45);
    highp float ta_sub48 = ta_y44 - floor(ta_y44);
    highp float ta_fade49 = ta_fade1(ta_sub48);
    highp float ta_sub50 = ta_x43 - floor(ta_x43);
    highp float ta_fade51 = ta_fade1(ta_sub50);
    highp float ta_cell52 = ta_cell3(ta_x43, ta_sm46);
    highp float ta_cell53 = ta_cell3(ta_y44, ta_sm46);
    highp float ta_add54 = ta_perm0(ta_cell52) + ta_cell53;
    highp float ta_cell55 = ta_cell3(ta_z45, ta_sm46);
    highp float ta_add56 = ta_perm0(ta_add54) + ta_cell55;
    highp float ta_add57 = ta_perm0(ta_cell52 + 1.0) + ta_cell53;
    highp float ta_add58 = ta_perm0(ta_add57) + ta_cell55;
    highp float ta_sub59 = ta_sub50 - 1.0;
    highp float ta_add60 = ta_perm0(ta_add54 + 1.0) + ta_cell55;
    highp float ta_sub61 = ta_sub48 - 1.0;
    highp float ta_add62 = ta_perm0(ta_add57 + 1.0) + ta_cell55;
    highp float ta_sub63 = ta_sub47 - 1.0;
    highp float ta_lerp64 = ta_lerp2(ta_fade49, ta_lerp2(ta_fade51, ta_grad4(ta_perm0(ta_add56 + 1.0), ta_sub50, ta_sub48, ta_sub63), ta_grad4(ta_perm0(ta_add58 + 1.0), ta_sub59, ta_sub48, ta_sub63)), ta_lerp2(ta_fade51, ta_grad4(ta_perm0(ta_add60 + 1.0), ta_sub50, ta_sub61, ta_sub63), ta_grad4(ta_perm0(ta_add62 + 1.0), ta_sub59, ta_sub61, ta_sub63)));
    return 0.96 * ta_lerp2(ta_fade1(ta_sub47), ta_lerp2(ta_fade49, ta_lerp2(ta_fade51, ta_grad4(ta_perm0(ta_add56), ta_sub50, ta_sub48, ta_sub47), ta_grad4(ta_perm0(ta_add58), ta_sub59, ta_sub48, ta_sub47)), ta_lerp2(ta_fade51, ta_grad4(ta_perm0(ta_add60), ta_sub50, ta_sub61, ta_sub47), ta_grad4(ta_perm0(ta_add62), ta_sub59, ta_sub61, ta_sub47))), ta_lerp64);
}

/* sin(x): x less k pi/2 in three parts (k the nearest integer to x 2/pi), then the sine or cosine polynomial by k mod 4 */
highp float ta_sin6(highp float ta_x66)
{
    highp float ta_floor67 = floor(ta_x66 * 0.6366197466850281 + 0.5);
    highp float ta_sub68 = ta_floor67 - 4.0 * floor(ta_floor67 * 0.25);
    highp float ta_sub69 = ta_x66 - ta_floor67 * 1.5703125 - ta_floor67 * 0.0004837512969970703 - ta_floor67 * 7.549790126404332e-08;
    highp float ta_mul70 = ta_sub69 * ta_sub69;
    highp float ta_add71 = ta_sub69 + ta_sub69 * ta_mul70 * (ta_mul70 * (ta_mul70 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    highp float ta_add72 = 1.0 - ta_mul70 * 0.5 + ta_mul70 * ta_mul70 * (ta_mul70 * (ta_mul70 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return ta_sub68 < 0.5 ? ta_add71 : (ta_sub68 < 1.5 ? ta_add72 : (ta_sub68 < 2.5 ? -ta_add71 : -ta_add72));
}

/* cos(x) as sin(x) one quadrant on */
highp float ta_cos7(highp float ta_x74)
{
    highp float ta_floor75 = floor(ta_x74 * 0.6366197466850281 + 0.5);
    highp float ta_add76 = ta_floor75 + 1.0;
    highp float ta_sub77 = ta_add76 - 4.0 * floor(ta_add76 * 0.25);
    highp float ta_sub78 = ta_x74 - ta_floor75 * 1.5703125 - ta_floor75 * 0.0004837512969970703 - ta_floor75 * 7.549790126404332e-08;
    highp float ta_mul79 = ta_sub78 * ta_sub78;
    highp float ta_add80 = ta_sub78 + ta_sub78 * ta_mul79 * (ta_mul79 * (ta_mul79 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    highp float ta_add81 = 1.0 - ta_mul79 * 0.5 + ta_mul79 * ta_mul79 * (ta_mul79 * (ta_mul79 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return ta_sub77 < 0.5 ? ta_add80 : (ta_sub77 < 1.5 ? ta_add81 : (ta_sub77 < 2.5 ? -ta_add80 : -ta_add81));
}

/* exp(x): k the nearest integer to x / ln 2, the polynomial of x - k ln 2 (ln 2 in two parts) times 2^k built from the bits of k */
highp float ta_exp8(highp float ta_x83)
{
    highp float ta_min84 = min(max(ta_x83, (-87.0)), 88.0);
    highp float ta_floor85 = floor(ta_min84 * 1.4426950216293335 + 0.5);
    highp float ta_sub86 = ta_min84 - ta_floor85 * 0.693359375 - ta_floor85 * (-0.00021219444170128554);
    highp float ta_abs87 = abs(ta_floor85);
    highp float ta_floor88 = floor(ta_abs87);
    highp float ta_mul89 = (ta_sub86 * ta_sub86 * (((((0.00019875691214110702 * ta_sub86 + 0.001398199936375022) * ta_sub86 + 0.008333452045917511) * ta_sub86 + 0.04166579619050026) * ta_sub86 + 0.1666666567325592) * ta_sub86 + 0.5) + ta_sub86 + 1.0) * (ta_floor88 - 2.0 * floor(ta_floor88 * 0.5) < 0.5 ? 1.0 : (ta_floor85 < 0.0 ? 0.5 : 2.0));
    highp float ta_floor90 = floor(ta_abs87 * 0.5);
    highp float ta_floor91 = floor(ta_abs87 * 0.25);
    highp float ta_floor92 = floor(ta_abs87 * 0.125);
    highp float ta_mul93 = ta_mul89 * (ta_floor90 - 2.0 * floor(ta_floor90 * 0.5) < 0.5 ? 1.0 : (ta_floor85 < 0.0 ? 0.25 : 4.0)) * (ta_floor91 - 2.0 * floor(ta_floor91 * 0.5) < 0.5 ? 1.0 : (ta_floor85 < 0.0 ? 0.0625 : 16.0)) * (ta_floor92 - 2.0 * floor(ta_floor92 * 0.5) < 0.5 ? 1.0 : (ta_floor85 < 0.0 ? 0.00390625 : 256.0));
    highp float ta_floor94 = floor(ta_abs87 * 0.0625);
    highp float ta_floor95 = floor(ta_abs87 * 0.03125);
    highp float ta_floor96 = floor(ta_abs87 * 0.015625);
    return ta_mul93 * (ta_floor94 - 2.0 * floor(ta_floor94 * 0.5) < 0.5 ? 1.0 : (ta_floor85 < 0.0 ? 1.52587890625e-05 : 65536.0)) * (ta_floor95 - 2.0 * floor(ta_floor95 * 0.5) < 0.5 ? 1.0 : (ta_floor85 < 0.0 ? 2.3283064365386963e-10 : 4294967296.0)) * (ta_floor96 - 2.0 * floor(ta_floor96 * 0.5) < 0.5 ? 1.0 : (ta_floor85 < 0.0 ? 5.421010862427522e-20 : 1.8446744073709552e+19));
}

highp vec3 ta_color(highp vec3 ta_P, highp float ntime)
{
    highp float ta_dot98 = ta_P.x * vec3(1.0, 0.0, 0.0).x + ta_P.y * vec3(1.0, 0.0, 0.0).y + ta_P.z * vec3(1.0, 0.0, 0.0).z;
    highp float ta_dot99 = ta_P.x * vec3(0.0, 1.0, 0.0).x + ta_P.y * vec3(0.0, 1.0, 0.0).y + ta_P.z * vec3(0.0, 1.0, 0.0).z;
    highp float ta_div100 = 1.0 / (1.0 + (ta_dot98 * ta_dot98 + ta_dot99 * ta_dot99) / 0.2025);
    highp float ta_exp101 = ta_exp8(0.3 * ntime * ta_div100);
    highp float ta_mul102 = 9.42477796076938 * ntime * ta_div100;
    highp float ta_cos103 = ta_cos7(ta_mul102);
    highp float ta_sin104 = ta_sin6(ta_mul102);
    highp vec3 ta_vadd105 = ta_P + (vec3(1.0, 0.0, 0.0) * (ta_exp101 * (ta_dot98 * ta_cos103 + ta_dot99 * ta_sin104) - ta_dot98) + vec3(0.0, 1.0, 0.0) * (ta_exp101 * (ta_dot99 * ta_cos103 - ta_dot98 * ta_sin104) - ta_dot99));
    highp vec3 ta_vadd106 = ta_vadd105 * 2.0 + vec3(0.0, 0.0, 0.37);
    highp vec3 ta_vscale107 = ta_vadd106 * 2.0;
    highp vec3 ta_vscale108 = ta_vadd106 * 4.0;
    highp float ta_add109 = abs(ta_snoise5(ta_vadd106.x, ta_vadd106.y, ta_vadd106.z, 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale107.x, ta_vscale107.y, ta_vscale107.z, 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale108.x, ta_vscale108.y, ta_vscale108.z, 2.0));
    highp vec3 ta_vscale110 = ta_vadd106 * 8.0;
    highp float ta_add111 = 0.5 + 0.5 * ta_sin6(min(max(6.0 * (ta_vadd105.x * vec3(1.0, 0.0, 0.0).x + ta_vadd105.y * vec3(1.0, 0.0, 0.0).y + ta_vadd105.z * vec3(1.0, 0.0, 0.0).z + 0.8 * (ta_add109 + 0.125 * abs(ta_snoise5(ta_vscale110.x, ta_vscale110.y, ta_vscale110.z, 3.0)))), (-1e+15)), 1e+15));
    highp float ta_mul112 = 4.0 * min(max(ta_add111, 0.0), 1.0);
    highp float ta_min113 = min(floor(ta_mul112), 3.0);
    highp vec3 ta_vsellt114 = ta_min113 < 2.0 ? vec3(0.0, 0.05, 0.15) : (ta_min113 < 3.0 ? vec3(0.0, 0.2, 0.4) : vec3(0.1, 0.45, 0.6));
    highp vec3 ta_vscale115 = ta_vsellt114 * (-0.5);
    highp vec3 ta_vsellt116 = ta_min113 < 2.0 ? (ta_min113 < 1.0 ? vec3(0.0, 0.05, 0.15) : vec3(0.0, 0.2, 0.4)) : (ta_min113 < 3.0 ? vec3(0.1, 0.45, 0.6) : vec3(0.6, 0.85, 0.9));
    highp vec3 ta_vsellt117 = ta_min113 < 2.0 ? (ta_min113 < 1.0 ? vec3(0.0, 0.2, 0.4) : vec3(0.1, 0.45, 0.6)) : (ta_min113 < 3.0 ? vec3(0.6, 0.85, 0.9) : vec3(0.95, 1.0, 1.0));
    highp vec3 ta_vsellt118 = ta_min113 < 2.0 ? (ta_min113 < 1.0 ? vec3(0.1, 0.45, 0.6) : vec3(0.6, 0.85, 0.9)) : vec3(0.95, 1.0, 1.0);
    highp float ta_sub119 = ta_mul112 - ta_min113;
    highp vec3 ta_vscale120 = ((ta_vscale115 + ta_vsellt116 * 1.5 + ta_vsellt117 * (-1.5) + ta_vsellt118 * 0.5) * ta_sub119 + (ta_vsellt114 + ta_vsellt116 * (-2.5) + ta_vsellt117 * 2.0 + ta_vsellt118 * (-0.5))) * ta_sub119;
    highp vec3 ta_rgb10 = (ta_vscale120 + (ta_vscale115 + ta_vsellt117 * 0.5)) * ta_sub119 + ta_vsellt116;
    return ta_rgb10;
}

highp float ta_srgb16(highp float v)
{
    v = min(max(v, 0.0), 1.0);
    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    highp float ta_frame12 = floor(iTime * 24.0);
    highp float ntime = min(max(ta_frame12, 0.0), 3.0) / 3.0;
    highp float ta_scale13 = min(iResolution.x / 64.0, iResolution.y / 64.0);
    highp vec2 ta_px14 = (fragCoord - 0.5 * (iResolution.xy - ta_scale13 * vec2(64.0, 64.0))) / ta_scale13;
    bool ta_inside15 = ta_px14.x >= 0.0 && ta_px14.y >= 0.0 && ta_px14.x <= 64.0 && ta_px14.y <= 64.0;
    /* The reference camera: orthographic, down -z onto the plane z = 0;
     * the texture point is the pixel centre on the view window. */
    highp vec3 ta_w124 = vec3((-1.0) + ta_px14.x * 0.03125, (-1.0) + ta_px14.y * 0.03125, 0.0);
    highp vec3 ta_P122 = vec3(ta_w124.x, ta_w124.y, 0.0);
    highp vec3 ta_c123 = ta_color(ta_P122, ntime);
    highp vec3 ta_out11;
    ta_out11 = ta_c123;
    if (!ta_inside15)
        ta_out11 = vec3(0.0);
    fragColor = vec4(ta_srgb16(ta_out11.x), ta_srgb16(ta_out11.y), ta_srgb16(ta_out11.z), 1.0);
}
