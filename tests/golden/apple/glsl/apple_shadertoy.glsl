/* texanim Shadertoy form apple (exact mode: the reference noise): generated, do not edit.
 * Paste into Shadertoy's Image tab as it is. The scene's 64 x 64 view is
 * fitted to iResolution; frame i of 4 shows from iTime = i / 24 s, the last
 * one held after the end.
 * Colour is sRGB-encoded, as the 8-bit PNGs of texanim render. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float apple_perm0(highp float apple_v15)
{
    highp float apple_imod16 = apple_v15 - 289.0 * floor((apple_v15 + 0.5) / 289.0);
    highp float apple_mul17 = (34.0 * apple_imod16 + 10.0) * apple_imod16;
    return apple_mul17 - 289.0 * floor((apple_mul17 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float apple_fade1(highp float apple_t19)
{
    return apple_t19 * apple_t19 * apple_t19 * (apple_t19 * (apple_t19 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float apple_lerp2(highp float apple_t21, highp float apple_a22, highp float apple_b23)
{
    return apple_a22 + apple_t21 * (apple_b23 - apple_a22);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float apple_cell3(highp float apple_v25, highp float apple_sm26)
{
    highp float apple_add27 = floor(apple_v25) + apple_sm26;
    highp float apple_sub28 = apple_add27 - 289.0 * floor(apple_add27 * 0.0034602076124567475);
    highp float apple_sellt29 = apple_sub28 < 0.0 ? apple_sub28 + 289.0 : apple_sub28;
    return apple_sellt29 < 288.5 ? apple_sellt29 : apple_sellt29 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
highp float apple_grad4(highp float apple_h31, highp float apple_x32, highp float apple_y33, highp float apple_z34)
{
    highp float apple_imod35 = apple_h31 - 16.0 * floor((apple_h31 + 0.5) / 16.0);
    highp float apple_imod36 = apple_imod35 - 2.0 * floor((apple_imod35 + 0.5) / 2.0);
    highp float apple_sellt37 = apple_imod35 < 7.5 ? apple_x32 : apple_y33;
    highp float apple_floor38 = floor(apple_imod35 * 0.5);
    highp float apple_sellt39 = apple_imod35 < 3.5 ? apple_y33 : (apple_imod35 < 11.5 ? apple_z34 : (apple_imod36 < 0.5 ? apple_x32 : apple_z34));
    return (apple_imod36 < 0.5 ? apple_sellt37 : -apple_sellt37) + (apple_floor38 - 2.0 * floor((apple_floor38 + 0.5) / 2.0) < 0.5 ? apple_sellt39 : -apple_sellt39);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
highp float apple_snoise5(highp float apple_x41, highp float apple_y42, highp float apple_z43, highp float apple_sm44)
{
    highp float apple_sub45 = apple_z43 - floor(apple_z43);
    highp float apple_sub46 = apple_y42 - floor(apple_y42);
    highp float apple_fade47 = apple_fade1(apple_sub46);
    highp float apple_sub48 = apple_x41 - floor(apple_x41);
    highp float apple_fade49 = apple_fade1(apple_sub48);
    highp float apple_cell50 = apple_cell3(apple_x41, apple_sm44);
    highp float apple_cell51 = apple_cell3(apple_y42, apple_sm44);
    highp float apple_add52 = apple_perm0(apple_cell50) + apple_cell51;
    highp float apple_cell53 = apple_cell3(apple_z43, apple_sm44);
    highp float apple_add54 = apple_perm0(apple_add52) + apple_cell53;
    highp float apple_add55 = apple_perm0(apple_cell50 + 1.0) + apple_cell51;
    highp float apple_add56 = apple_perm0(apple_add55) + apple_cell53;
    highp float apple_sub57 = apple_sub48 - 1.0;
    highp float apple_add58 = apple_perm0(apple_add52 + 1.0) + apple_cell53;
    highp float apple_sub59 = apple_sub46 - 1.0;
    highp float apple_add60 = apple_perm0(apple_add55 + 1.0) + apple_cell53;
    highp float apple_sub61 = apple_sub45 - 1.0;
    highp float apple_lerp62 = apple_lerp2(apple_fade47, apple_lerp2(apple_fade49, apple_grad4(apple_perm0(apple_add54 + 1.0), apple_sub48, apple_sub46, apple_sub61), apple_grad4(apple_perm0(apple_add56 + 1.0), apple_sub57, apple_sub46, apple_sub61)), apple_lerp2(apple_fade49, apple_grad4(apple_perm0(apple_add58 + 1.0), apple_sub48, apple_sub59, apple_sub61), apple_grad4(apple_perm0(apple_add60 + 1.0), apple_sub57, apple_sub59, apple_sub61)));
    return 0.96 * apple_lerp2(apple_fade1(apple_sub45), apple_lerp2(apple_fade47, apple_lerp2(apple_fade49, apple_grad4(apple_perm0(apple_add54), apple_sub48, apple_sub46, apple_sub45), apple_grad4(apple_perm0(apple_add56), apple_sub57, apple_sub46, apple_sub45)), apple_lerp2(apple_fade49, apple_grad4(apple_perm0(apple_add58), apple_sub48, apple_sub59, apple_sub45), apple_grad4(apple_perm0(apple_add60), apple_sub57, apple_sub59, apple_sub45))), apple_lerp62);
}

/* sin(x): x less k pi/2 in three parts (k the nearest integer to x 2/pi), then the sine or cosine polynomial by k mod 4 */
highp float apple_sin6(highp float apple_x64)
{
    highp float apple_floor65 = floor(apple_x64 * 0.6366197466850281 + 0.5);
    highp float apple_sub66 = apple_floor65 - 4.0 * floor(apple_floor65 * 0.25);
    highp float apple_sub67 = apple_x64 - apple_floor65 * 1.5703125 - apple_floor65 * 0.0004837512969970703 - apple_floor65 * 7.549790126404332e-08;
    highp float apple_mul68 = apple_sub67 * apple_sub67;
    highp float apple_add69 = apple_sub67 + apple_sub67 * apple_mul68 * (apple_mul68 * (apple_mul68 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    highp float apple_add70 = 1.0 - apple_mul68 * 0.5 + apple_mul68 * apple_mul68 * (apple_mul68 * (apple_mul68 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return apple_sub66 < 0.5 ? apple_add69 : (apple_sub66 < 1.5 ? apple_add70 : (apple_sub66 < 2.5 ? -apple_add69 : -apple_add70));
}

highp vec3 apple_color(highp vec3 apple_P, highp float ntime)
{
    highp vec3 apple_vadd72 = apple_P * 2.5 + vec3(0.5, 0.2, 0.37);
    highp vec3 apple_vscale73 = apple_vadd72 * 2.0;
    highp vec3 apple_vscale74 = apple_vadd72 * 4.0;
    highp float apple_add75 = apple_snoise5(apple_vadd72.x, apple_vadd72.y, apple_vadd72.z, 0.0) + 0.5 * apple_snoise5(apple_vscale73.x, apple_vscale73.y, apple_vscale73.z, 1.0) + 0.25 * apple_snoise5(apple_vscale74.x, apple_vscale74.y, apple_vscale74.z, 2.0);
    highp vec3 apple_vscale76 = apple_vadd72 * 8.0;
    highp vec3 apple_vscale77 = apple_vadd72 * 16.0;
    highp vec3 apple_vadd78 = apple_P * 3.0 + vec3(0.0, 0.0, 0.11);
    highp vec3 apple_vscale79 = apple_vadd78 * 2.0;
    highp vec3 apple_vscale80 = apple_vadd78 * 4.0;
    highp float apple_add81 = abs(apple_snoise5(apple_vadd78.x, apple_vadd78.y, apple_vadd78.z, 0.0)) + 0.5 * abs(apple_snoise5(apple_vscale79.x, apple_vscale79.y, apple_vscale79.z, 1.0)) + 0.25 * abs(apple_snoise5(apple_vscale80.x, apple_vscale80.y, apple_vscale80.z, 2.0));
    highp vec3 apple_vscale82 = apple_vadd78 * 8.0;
    highp float apple_add83 = 0.5 + 0.5 * apple_sin6(min(max(14.0 * (apple_P.x * vec3(0.0, 1.0, 0.0).x + apple_P.y * vec3(0.0, 1.0, 0.0).y + apple_P.z * vec3(0.0, 1.0, 0.0).z + 0.3 * (apple_add81 + 0.125 * abs(apple_snoise5(apple_vscale82.x, apple_vscale82.y, apple_vscale82.z, 3.0)))), (-1e+15)), 1e+15));
    highp float apple_add84 = 0.5 + 0.6 * (apple_add75 + 0.125 * apple_snoise5(apple_vscale76.x, apple_vscale76.y, apple_vscale76.z, 3.0) + 0.0625 * apple_snoise5(apple_vscale77.x, apple_vscale77.y, apple_vscale77.z, 4.0)) + 0.3 * apple_add83;
    highp float apple_mul85 = 3.0 * min(max(0.77 * apple_add84, 0.0), 1.0);
    highp float apple_min86 = min(floor(apple_mul85), 2.0);
    highp float apple_mul87 = min(max(ntime, 0.0), 1.0) * 2.0;
    highp float apple_clamp88 = min(max(floor(apple_mul87), 0.0), 1.0);
    highp float apple_sub89 = apple_mul87 - apple_clamp88;
    highp vec3 apple_vmix90 = vec3(apple_clamp88 < 0.5 ? 0.3 : 0.75, apple_clamp88 < 0.5 ? 0.55 : 0.65, apple_clamp88 < 0.5 ? 0.1 : 0.1) * (1.0 - apple_sub89) + vec3(apple_clamp88 < 0.5 ? 0.75 : 0.6, apple_clamp88 < 0.5 ? 0.65 : 0.05, apple_clamp88 < 0.5 ? 0.1 : 0.03) * apple_sub89;
    highp vec3 apple_vmix91 = vec3(apple_clamp88 < 0.5 ? 0.45 : 0.85, apple_clamp88 < 0.5 ? 0.7 : 0.75, apple_clamp88 < 0.5 ? 0.15 : 0.2) * (1.0 - apple_sub89) + vec3(apple_clamp88 < 0.5 ? 0.85 : 0.8, apple_clamp88 < 0.5 ? 0.75 : 0.15, apple_clamp88 < 0.5 ? 0.2 : 0.05) * apple_sub89;
    highp vec3 apple_vsellt92 = apple_min86 < 1.0 ? vec3(apple_clamp88 < 0.5 ? 0.15 : 0.5, apple_clamp88 < 0.5 ? 0.35 : 0.45, apple_clamp88 < 0.5 ? 0.05 : 0.05) * (1.0 - apple_sub89) + vec3(apple_clamp88 < 0.5 ? 0.5 : 0.35, apple_clamp88 < 0.5 ? 0.45 : 0.02, apple_clamp88 < 0.5 ? 0.05 : 0.02) * apple_sub89 : (apple_min86 < 2.0 ? apple_vmix90 : apple_vmix91);
    highp vec3 apple_vscale93 = (apple_vsellt92 * (-1.0) + (apple_min86 < 1.0 ? apple_vmix90 : (apple_min86 < 2.0 ? apple_vmix91 : vec3(apple_clamp88 < 0.5 ? 0.6 : 0.9, apple_clamp88 < 0.5 ? 0.8 : 0.85, apple_clamp88 < 0.5 ? 0.3 : 0.4) * (1.0 - apple_sub89) + vec3(apple_clamp88 < 0.5 ? 0.9 : 0.9, apple_clamp88 < 0.5 ? 0.85 : 0.45, apple_clamp88 < 0.5 ? 0.4 : 0.2) * apple_sub89))) * (apple_mul85 - apple_min86);
    highp vec3 apple_rgb8 = apple_vscale93 + apple_vsellt92;
    return apple_rgb8;
}

highp float apple_srgb14(highp float v)
{
    v = min(max(v, 0.0), 1.0);
    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    highp float apple_frame10 = floor(iTime * 24.0);
    highp float ntime = min(max(apple_frame10, 0.0), 3.0) / 3.0;
    highp float apple_scale11 = min(iResolution.x / 64.0, iResolution.y / 64.0);
    highp vec2 apple_px12 = (fragCoord - 0.5 * (iResolution.xy - apple_scale11 * vec2(64.0, 64.0))) / apple_scale11;
    bool apple_inside13 = apple_px12.x >= 0.0 && apple_px12.y >= 0.0 && apple_px12.x <= 64.0 && apple_px12.y <= 64.0;
    /* The reference camera: perspective, eye (0, 0, 4), fov 35, onto the sphere of radius 1.
     * W is the window coordinate; along (sx, sy, -1), with q = sx^2 + sy^2,
     * (1 + q) s^2 - 2 D s + D^2 - r^2 = 0 and its discriminant r^2 - q (D^2 - r^2)
     * (a miss where negative); the eye is outside: the nearer root
     * s = (D^2 - r^2) / (D + sqrt), z = (D sqrt + r^2) / (D + sqrt). */
    highp vec3 apple_w97 = vec3(apple_px12.x * 0.03125 - 1.0, (apple_px12.y * 0.03125 - 1.0) * 1.0, 0.0);
    highp float apple_sx98 = apple_w97.x * 0.3152987888789835;
    highp float apple_sy99 = apple_w97.y * 0.3152987888789835;
    highp float apple_q100 = apple_sx98 * apple_sx98 + apple_sy99 * apple_sy99;
    highp float apple_disc101 = 1.0 - apple_q100 * 15.0;
    highp float apple_sq102 = sqrt(max(apple_disc101, 0.0));
    highp float apple_s103 = 15.0 / (4.0 + apple_sq102);
    highp vec3 apple_P95 = vec3(apple_s103 * apple_sx98, apple_s103 * apple_sy99, (4.0 * apple_sq102 + 1.0) / (4.0 + apple_sq102));
    highp float apple_hit104 = apple_disc101 < 0.0 ? 0.0 : 1.0;
    highp float apple_nx105 = apple_P95.x / 1.0;
    highp float apple_ny106 = apple_P95.y / 1.0;
    highp float apple_nz107 = apple_P95.z / 1.0;
    highp vec3 apple_c96 = apple_color(apple_P95, ntime);
    highp vec3 apple_out9;
    if (apple_hit104 > 0.5) {
        /* Lambert: ambient + (1 - ambient) max(0, N . L) */
        apple_out9 = (apple_c96 * (0.2 + 0.8 * max(0.0, apple_nx105 * (-0.48507125007266594) + apple_ny106 * 0.48507125007266594 + apple_nz107 * 0.7276068751089989)));
    } else {
        apple_out9 = vec3(0.0, 0.0, 0.0);
    }
    if (!apple_inside13)
        apple_out9 = vec3(0.0);
    fragColor = vec4(apple_srgb14(apple_out9.x), apple_srgb14(apple_out9.y), apple_srgb14(apple_out9.z), 1.0);
}
