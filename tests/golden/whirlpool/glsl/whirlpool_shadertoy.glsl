/* texanim Shadertoy form whirlpool (exact mode: the reference noise): generated, do not edit.
 * Paste into Shadertoy's Image tab as it is. The scene's 64 x 64 view is
 * fitted to iResolution; frame i of 4 shows from iTime = i / 24 s, the last
 * one held after the end.
 * Colour is sRGB-encoded, as the 8-bit PNGs of texanim render. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float whirlpool_perm0(highp float whirlpool_v17)
{
    highp float whirlpool_imod18 = whirlpool_v17 - 289.0 * floor((whirlpool_v17 + 0.5) / 289.0);
    highp float whirlpool_mul19 = (34.0 * whirlpool_imod18 + 10.0) * whirlpool_imod18;
    return whirlpool_mul19 - 289.0 * floor((whirlpool_mul19 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float whirlpool_fade1(highp float whirlpool_t21)
{
    return whirlpool_t21 * whirlpool_t21 * whirlpool_t21 * (whirlpool_t21 * (whirlpool_t21 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float whirlpool_lerp2(highp float whirlpool_t23, highp float whirlpool_a24, highp float whirlpool_b25)
{
    return whirlpool_a24 + whirlpool_t23 * (whirlpool_b25 - whirlpool_a24);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float whirlpool_cell3(highp float whirlpool_v27, highp float whirlpool_sm28)
{
    highp float whirlpool_add29 = floor(whirlpool_v27) + whirlpool_sm28;
    highp float whirlpool_sub30 = whirlpool_add29 - 289.0 * floor(whirlpool_add29 * 0.0034602076124567475);
    highp float whirlpool_sellt31 = whirlpool_sub30 < 0.0 ? whirlpool_sub30 + 289.0 : whirlpool_sub30;
    return whirlpool_sellt31 < 288.5 ? whirlpool_sellt31 : whirlpool_sellt31 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
highp float whirlpool_grad4(highp float whirlpool_h33, highp float whirlpool_x34, highp float whirlpool_y35, highp float whirlpool_z36)
{
    highp float whirlpool_imod37 = whirlpool_h33 - 16.0 * floor((whirlpool_h33 + 0.5) / 16.0);
    highp float whirlpool_imod38 = whirlpool_imod37 - 2.0 * floor((whirlpool_imod37 + 0.5) / 2.0);
    highp float whirlpool_sellt39 = whirlpool_imod37 < 7.5 ? whirlpool_x34 : whirlpool_y35;
    highp float whirlpool_floor40 = floor(whirlpool_imod37 * 0.5);
    highp float whirlpool_sellt41 = whirlpool_imod37 < 3.5 ? whirlpool_y35 : (whirlpool_imod37 < 11.5 ? whirlpool_z36 : (whirlpool_imod38 < 0.5 ? whirlpool_x34 : whirlpool_z36));
    return (whirlpool_imod38 < 0.5 ? whirlpool_sellt39 : -whirlpool_sellt39) + (whirlpool_floor40 - 2.0 * floor((whirlpool_floor40 + 0.5) / 2.0) < 0.5 ? whirlpool_sellt41 : -whirlpool_sellt41);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
highp float whirlpool_snoise5(highp float whirlpool_x43, highp float whirlpool_y44, highp float whirlpool_z45, highp float whirlpool_sm46)
{
    highp float whirlpool_sub47 = whirlpool_z45 - floor(whirlpool_z45);
    highp float whirlpool_sub48 = whirlpool_y44 - floor(whirlpool_y44);
    highp float whirlpool_fade49 = whirlpool_fade1(whirlpool_sub48);
    highp float whirlpool_sub50 = whirlpool_x43 - floor(whirlpool_x43);
    highp float whirlpool_fade51 = whirlpool_fade1(whirlpool_sub50);
    highp float whirlpool_cell52 = whirlpool_cell3(whirlpool_x43, whirlpool_sm46);
    highp float whirlpool_cell53 = whirlpool_cell3(whirlpool_y44, whirlpool_sm46);
    highp float whirlpool_add54 = whirlpool_perm0(whirlpool_cell52) + whirlpool_cell53;
    highp float whirlpool_cell55 = whirlpool_cell3(whirlpool_z45, whirlpool_sm46);
    highp float whirlpool_add56 = whirlpool_perm0(whirlpool_add54) + whirlpool_cell55;
    highp float whirlpool_add57 = whirlpool_perm0(whirlpool_cell52 + 1.0) + whirlpool_cell53;
    highp float whirlpool_add58 = whirlpool_perm0(whirlpool_add57) + whirlpool_cell55;
    highp float whirlpool_sub59 = whirlpool_sub50 - 1.0;
    highp float whirlpool_add60 = whirlpool_perm0(whirlpool_add54 + 1.0) + whirlpool_cell55;
    highp float whirlpool_sub61 = whirlpool_sub48 - 1.0;
    highp float whirlpool_add62 = whirlpool_perm0(whirlpool_add57 + 1.0) + whirlpool_cell55;
    highp float whirlpool_sub63 = whirlpool_sub47 - 1.0;
    highp float whirlpool_lerp64 = whirlpool_lerp2(whirlpool_fade49, whirlpool_lerp2(whirlpool_fade51, whirlpool_grad4(whirlpool_perm0(whirlpool_add56 + 1.0), whirlpool_sub50, whirlpool_sub48, whirlpool_sub63), whirlpool_grad4(whirlpool_perm0(whirlpool_add58 + 1.0), whirlpool_sub59, whirlpool_sub48, whirlpool_sub63)), whirlpool_lerp2(whirlpool_fade51, whirlpool_grad4(whirlpool_perm0(whirlpool_add60 + 1.0), whirlpool_sub50, whirlpool_sub61, whirlpool_sub63), whirlpool_grad4(whirlpool_perm0(whirlpool_add62 + 1.0), whirlpool_sub59, whirlpool_sub61, whirlpool_sub63)));
    return 0.96 * whirlpool_lerp2(whirlpool_fade1(whirlpool_sub47), whirlpool_lerp2(whirlpool_fade49, whirlpool_lerp2(whirlpool_fade51, whirlpool_grad4(whirlpool_perm0(whirlpool_add56), whirlpool_sub50, whirlpool_sub48, whirlpool_sub47), whirlpool_grad4(whirlpool_perm0(whirlpool_add58), whirlpool_sub59, whirlpool_sub48, whirlpool_sub47)), whirlpool_lerp2(whirlpool_fade51, whirlpool_grad4(whirlpool_perm0(whirlpool_add60), whirlpool_sub50, whirlpool_sub61, whirlpool_sub47), whirlpool_grad4(whirlpool_perm0(whirlpool_add62), whirlpool_sub59, whirlpool_sub61, whirlpool_sub47))), whirlpool_lerp64);
}

/* sin(x): x less k pi/2 in three parts (k the nearest integer to x 2/pi), then the sine or cosine polynomial by k mod 4 */
highp float whirlpool_sin6(highp float whirlpool_x66)
{
    highp float whirlpool_floor67 = floor(whirlpool_x66 * 0.6366197466850281 + 0.5);
    highp float whirlpool_sub68 = whirlpool_floor67 - 4.0 * floor(whirlpool_floor67 * 0.25);
    highp float whirlpool_sub69 = whirlpool_x66 - whirlpool_floor67 * 1.5703125 - whirlpool_floor67 * 0.0004837512969970703 - whirlpool_floor67 * 7.549790126404332e-08;
    highp float whirlpool_mul70 = whirlpool_sub69 * whirlpool_sub69;
    highp float whirlpool_add71 = whirlpool_sub69 + whirlpool_sub69 * whirlpool_mul70 * (whirlpool_mul70 * (whirlpool_mul70 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    highp float whirlpool_add72 = 1.0 - whirlpool_mul70 * 0.5 + whirlpool_mul70 * whirlpool_mul70 * (whirlpool_mul70 * (whirlpool_mul70 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return whirlpool_sub68 < 0.5 ? whirlpool_add71 : (whirlpool_sub68 < 1.5 ? whirlpool_add72 : (whirlpool_sub68 < 2.5 ? -whirlpool_add71 : -whirlpool_add72));
}

/* cos(x) as sin(x) one quadrant on */
highp float whirlpool_cos7(highp float whirlpool_x74)
{
    highp float whirlpool_floor75 = floor(whirlpool_x74 * 0.6366197466850281 + 0.5);
    highp float whirlpool_add76 = whirlpool_floor75 + 1.0;
    highp float whirlpool_sub77 = whirlpool_add76 - 4.0 * floor(whirlpool_add76 * 0.25);
    highp float whirlpool_sub78 = whirlpool_x74 - whirlpool_floor75 * 1.5703125 - whirlpool_floor75 * 0.0004837512969970703 - whirlpool_floor75 * 7.549790126404332e-08;
    highp float whirlpool_mul79 = whirlpool_sub78 * whirlpool_sub78;
    highp float whirlpool_add80 = whirlpool_sub78 + whirlpool_sub78 * whirlpool_mul79 * (whirlpool_mul79 * (whirlpool_mul79 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    highp float whirlpool_add81 = 1.0 - whirlpool_mul79 * 0.5 + whirlpool_mul79 * whirlpool_mul79 * (whirlpool_mul79 * (whirlpool_mul79 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return whirlpool_sub77 < 0.5 ? whirlpool_add80 : (whirlpool_sub77 < 1.5 ? whirlpool_add81 : (whirlpool_sub77 < 2.5 ? -whirlpool_add80 : -whirlpool_add81));
}

/* exp(x): k the nearest integer to x / ln 2, the polynomial of x - k ln 2 (ln 2 in two parts) times 2^k built from the bits of k */
highp float whirlpool_exp8(highp float whirlpool_x83)
{
    highp float whirlpool_min84 = min(max(whirlpool_x83, (-87.0)), 88.0);
    highp float whirlpool_floor85 = floor(whirlpool_min84 * 1.4426950216293335 + 0.5);
    highp float whirlpool_sub86 = whirlpool_min84 - whirlpool_floor85 * 0.693359375 - whirlpool_floor85 * (-0.00021219444170128554);
    highp float whirlpool_abs87 = abs(whirlpool_floor85);
    highp float whirlpool_floor88 = floor(whirlpool_abs87);
    highp float whirlpool_mul89 = (whirlpool_sub86 * whirlpool_sub86 * (((((0.00019875691214110702 * whirlpool_sub86 + 0.001398199936375022) * whirlpool_sub86 + 0.008333452045917511) * whirlpool_sub86 + 0.04166579619050026) * whirlpool_sub86 + 0.1666666567325592) * whirlpool_sub86 + 0.5) + whirlpool_sub86 + 1.0) * (whirlpool_floor88 - 2.0 * floor(whirlpool_floor88 * 0.5) < 0.5 ? 1.0 : (whirlpool_floor85 < 0.0 ? 0.5 : 2.0));
    highp float whirlpool_floor90 = floor(whirlpool_abs87 * 0.5);
    highp float whirlpool_floor91 = floor(whirlpool_abs87 * 0.25);
    highp float whirlpool_floor92 = floor(whirlpool_abs87 * 0.125);
    highp float whirlpool_mul93 = whirlpool_mul89 * (whirlpool_floor90 - 2.0 * floor(whirlpool_floor90 * 0.5) < 0.5 ? 1.0 : (whirlpool_floor85 < 0.0 ? 0.25 : 4.0)) * (whirlpool_floor91 - 2.0 * floor(whirlpool_floor91 * 0.5) < 0.5 ? 1.0 : (whirlpool_floor85 < 0.0 ? 0.0625 : 16.0)) * (whirlpool_floor92 - 2.0 * floor(whirlpool_floor92 * 0.5) < 0.5 ? 1.0 : (whirlpool_floor85 < 0.0 ? 0.00390625 : 256.0));
    highp float whirlpool_floor94 = floor(whirlpool_abs87 * 0.0625);
    highp float whirlpool_floor95 = floor(whirlpool_abs87 * 0.03125);
    highp float whirlpool_floor96 = floor(whirlpool_abs87 * 0.015625);
    return whirlpool_mul93 * (whirlpool_floor94 - 2.0 * floor(whirlpool_floor94 * 0.5) < 0.5 ? 1.0 : (whirlpool_floor85 < 0.0 ? 1.52587890625e-05 : 65536.0)) * (whirlpool_floor95 - 2.0 * floor(whirlpool_floor95 * 0.5) < 0.5 ? 1.0 : (whirlpool_floor85 < 0.0 ? 2.3283064365386963e-10 : 4294967296.0)) * (whirlpool_floor96 - 2.0 * floor(whirlpool_floor96 * 0.5) < 0.5 ? 1.0 : (whirlpool_floor85 < 0.0 ? 5.421010862427522e-20 : 1.8446744073709552e+19));
}

highp vec3 whirlpool_color(highp vec3 whirlpool_P, highp float ntime)
{
    highp float whirlpool_dot98 = whirlpool_P.x * vec3(1.0, 0.0, 0.0).x + whirlpool_P.y * vec3(1.0, 0.0, 0.0).y + whirlpool_P.z * vec3(1.0, 0.0, 0.0).z;
    highp float whirlpool_dot99 = whirlpool_P.x * vec3(0.0, 1.0, 0.0).x + whirlpool_P.y * vec3(0.0, 1.0, 0.0).y + whirlpool_P.z * vec3(0.0, 1.0, 0.0).z;
    highp float whirlpool_div100 = 1.0 / (1.0 + (whirlpool_dot98 * whirlpool_dot98 + whirlpool_dot99 * whirlpool_dot99) / 0.2025);
    highp float whirlpool_exp101 = whirlpool_exp8(0.3 * ntime * whirlpool_div100);
    highp float whirlpool_mul102 = 9.42477796076938 * ntime * whirlpool_div100;
    highp float whirlpool_cos103 = whirlpool_cos7(whirlpool_mul102);
    highp float whirlpool_sin104 = whirlpool_sin6(whirlpool_mul102);
    highp vec3 whirlpool_vadd105 = whirlpool_P + (vec3(1.0, 0.0, 0.0) * (whirlpool_exp101 * (whirlpool_dot98 * whirlpool_cos103 + whirlpool_dot99 * whirlpool_sin104) - whirlpool_dot98) + vec3(0.0, 1.0, 0.0) * (whirlpool_exp101 * (whirlpool_dot99 * whirlpool_cos103 - whirlpool_dot98 * whirlpool_sin104) - whirlpool_dot99));
    highp vec3 whirlpool_vadd106 = whirlpool_vadd105 * 2.0 + vec3(0.0, 0.0, 0.37);
    highp vec3 whirlpool_vscale107 = whirlpool_vadd106 * 2.0;
    highp vec3 whirlpool_vscale108 = whirlpool_vadd106 * 4.0;
    highp float whirlpool_add109 = abs(whirlpool_snoise5(whirlpool_vadd106.x, whirlpool_vadd106.y, whirlpool_vadd106.z, 0.0)) + 0.5 * abs(whirlpool_snoise5(whirlpool_vscale107.x, whirlpool_vscale107.y, whirlpool_vscale107.z, 1.0)) + 0.25 * abs(whirlpool_snoise5(whirlpool_vscale108.x, whirlpool_vscale108.y, whirlpool_vscale108.z, 2.0));
    highp vec3 whirlpool_vscale110 = whirlpool_vadd106 * 8.0;
    highp float whirlpool_add111 = 0.5 + 0.5 * whirlpool_sin6(min(max(6.0 * (whirlpool_vadd105.x * vec3(1.0, 0.0, 0.0).x + whirlpool_vadd105.y * vec3(1.0, 0.0, 0.0).y + whirlpool_vadd105.z * vec3(1.0, 0.0, 0.0).z + 0.8 * (whirlpool_add109 + 0.125 * abs(whirlpool_snoise5(whirlpool_vscale110.x, whirlpool_vscale110.y, whirlpool_vscale110.z, 3.0)))), (-1e+15)), 1e+15));
    highp float whirlpool_mul112 = 4.0 * min(max(whirlpool_add111, 0.0), 1.0);
    highp float whirlpool_min113 = min(floor(whirlpool_mul112), 3.0);
    highp vec3 whirlpool_vsellt114 = whirlpool_min113 < 2.0 ? vec3(0.0, 0.05, 0.15) : (whirlpool_min113 < 3.0 ? vec3(0.0, 0.2, 0.4) : vec3(0.1, 0.45, 0.6));
    highp vec3 whirlpool_vscale115 = whirlpool_vsellt114 * (-0.5);
    highp vec3 whirlpool_vsellt116 = whirlpool_min113 < 2.0 ? (whirlpool_min113 < 1.0 ? vec3(0.0, 0.05, 0.15) : vec3(0.0, 0.2, 0.4)) : (whirlpool_min113 < 3.0 ? vec3(0.1, 0.45, 0.6) : vec3(0.6, 0.85, 0.9));
    highp vec3 whirlpool_vsellt117 = whirlpool_min113 < 2.0 ? (whirlpool_min113 < 1.0 ? vec3(0.0, 0.2, 0.4) : vec3(0.1, 0.45, 0.6)) : (whirlpool_min113 < 3.0 ? vec3(0.6, 0.85, 0.9) : vec3(0.95, 1.0, 1.0));
    highp vec3 whirlpool_vsellt118 = whirlpool_min113 < 2.0 ? (whirlpool_min113 < 1.0 ? vec3(0.1, 0.45, 0.6) : vec3(0.6, 0.85, 0.9)) : vec3(0.95, 1.0, 1.0);
    highp float whirlpool_sub119 = whirlpool_mul112 - whirlpool_min113;
    highp vec3 whirlpool_vscale120 = ((whirlpool_vscale115 + whirlpool_vsellt116 * 1.5 + whirlpool_vsellt117 * (-1.5) + whirlpool_vsellt118 * 0.5) * whirlpool_sub119 + (whirlpool_vsellt114 + whirlpool_vsellt116 * (-2.5) + whirlpool_vsellt117 * 2.0 + whirlpool_vsellt118 * (-0.5))) * whirlpool_sub119;
    highp vec3 whirlpool_rgb10 = (whirlpool_vscale120 + (whirlpool_vscale115 + whirlpool_vsellt117 * 0.5)) * whirlpool_sub119 + whirlpool_vsellt116;
    return whirlpool_rgb10;
}

highp float whirlpool_srgb16(highp float v)
{
    v = min(max(v, 0.0), 1.0);
    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    highp float whirlpool_frame12 = floor(iTime * 24.0);
    highp float ntime = min(max(whirlpool_frame12, 0.0), 3.0) / 3.0;
    highp float whirlpool_scale13 = min(iResolution.x / 64.0, iResolution.y / 64.0);
    highp vec2 whirlpool_px14 = (fragCoord - 0.5 * (iResolution.xy - whirlpool_scale13 * vec2(64.0, 64.0))) / whirlpool_scale13;
    bool whirlpool_inside15 = whirlpool_px14.x >= 0.0 && whirlpool_px14.y >= 0.0 && whirlpool_px14.x <= 64.0 && whirlpool_px14.y <= 64.0;
    /* The reference camera: orthographic, down -z onto the plane z = 0;
     * the texture point is the pixel centre on the view window. */
    highp vec3 whirlpool_w124 = vec3((-1.0) + whirlpool_px14.x * 0.03125, (-1.0) + whirlpool_px14.y * 0.03125, 0.0);
    highp vec3 whirlpool_P122 = vec3(whirlpool_w124.x, whirlpool_w124.y, 0.0);
    highp vec3 whirlpool_c123 = whirlpool_color(whirlpool_P122, ntime);
    highp vec3 whirlpool_out11;
    whirlpool_out11 = whirlpool_c123;
    if (!whirlpool_inside15)
        whirlpool_out11 = vec3(0.0);
    fragColor = vec4(whirlpool_srgb16(whirlpool_out11.x), whirlpool_srgb16(whirlpool_out11.y), whirlpool_srgb16(whirlpool_out11.z), 1.0);
}
