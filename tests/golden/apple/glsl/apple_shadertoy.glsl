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

/* sin(x): x less k pi/2 in three parts (k the nearest integer to x 2/pi), then the sine or cosine polynomial by k mod 4 */
highp float ta_sin6(highp float ta_x64)
{
    highp float ta_floor65 = floor(ta_x64 * 0.6366197466850281 + 0.5);
    highp float ta_sub66 = ta_floor65 - 4.0 * floor(ta_floor65 * 0.25);
    highp float ta_sub67 = ta_x64 - ta_floor65 * 1.5703125 - ta_floor65 * 0.0004837512969970703 - ta_floor65 * 7.549790126404332e-08;
    highp float ta_mul68 = ta_sub67 * ta_sub67;
    highp float ta_add69 = ta_sub67 + ta_sub67 * ta_mul68 * (ta_mul68 * (ta_mul68 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    highp float ta_add70 = 1.0 - ta_mul68 * 0.5 + ta_mul68 * ta_mul68 * (ta_mul68 * (ta_mul68 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return ta_sub66 < 0.5 ? ta_add69 : (ta_sub66 < 1.5 ? ta_add70 : (ta_sub66 < 2.5 ? -ta_add69 : -ta_add70));
}

highp vec3 ta_color(highp vec3 ta_P, highp float ntime)
{
    highp vec3 ta_vadd72 = ta_P * 2.5 + vec3(0.5, 0.2, 0.37);
    highp vec3 ta_vscale73 = ta_vadd72 * 2.0;
    highp vec3 ta_vscale74 = ta_vadd72 * 4.0;
    highp float ta_add75 = ta_snoise5(ta_vadd72.x, ta_vadd72.y, ta_vadd72.z, 0.0) + 0.5 * ta_snoise5(ta_vscale73.x, ta_vscale73.y, ta_vscale73.z, 1.0) + 0.25 * ta_snoise5(ta_vscale74.x, ta_vscale74.y, ta_vscale74.z, 2.0);
    highp vec3 ta_vscale76 = ta_vadd72 * 8.0;
    highp vec3 ta_vscale77 = ta_vadd72 * 16.0;
    highp vec3 ta_vadd78 = ta_P * 3.0 + vec3(0.0, 0.0, 0.11);
    highp vec3 ta_vscale79 = ta_vadd78 * 2.0;
    highp vec3 ta_vscale80 = ta_vadd78 * 4.0;
    highp float ta_add81 = abs(ta_snoise5(ta_vadd78.x, ta_vadd78.y, ta_vadd78.z, 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale79.x, ta_vscale79.y, ta_vscale79.z, 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale80.x, ta_vscale80.y, ta_vscale80.z, 2.0));
    highp vec3 ta_vscale82 = ta_vadd78 * 8.0;
    highp float ta_add83 = 0.5 + 0.5 * ta_sin6(min(max(14.0 * (ta_P.x * vec3(0.0, 1.0, 0.0).x + ta_P.y * vec3(0.0, 1.0, 0.0).y + ta_P.z * vec3(0.0, 1.0, 0.0).z + 0.3 * (ta_add81 + 0.125 * abs(ta_snoise5(ta_vscale82.x, ta_vscale82.y, ta_vscale82.z, 3.0)))), (-1e+15)), 1e+15));
    highp float ta_add84 = 0.5 + 0.6 * (ta_add75 + 0.125 * ta_snoise5(ta_vscale76.x, ta_vscale76.y, ta_vscale76.z, 3.0) + 0.0625 * ta_snoise5(ta_vscale77.x, ta_vscale77.y, ta_vscale77.z, 4.0)) + 0.3 * ta_add83;
    highp float ta_mul85 = 3.0 * min(max(0.77 * ta_add84, 0.0), 1.0);
    highp float ta_min86 = min(floor(ta_mul85), 2.0);
    highp float ta_mul87 = min(max(ntime, 0.0), 1.0) * 2.0;
    highp float ta_clamp88 = min(max(floor(ta_mul87), 0.0), 1.0);
    highp float ta_sub89 = ta_mul87 - ta_clamp88;
    highp vec3 ta_vmix90 = vec3(ta_clamp88 < 0.5 ? 0.3 : 0.75, ta_clamp88 < 0.5 ? 0.55 : 0.65, ta_clamp88 < 0.5 ? 0.1 : 0.1) * (1.0 - ta_sub89) + vec3(ta_clamp88 < 0.5 ? 0.75 : 0.6, ta_clamp88 < 0.5 ? 0.65 : 0.05, ta_clamp88 < 0.5 ? 0.1 : 0.03) * ta_sub89;
    highp vec3 ta_vmix91 = vec3(ta_clamp88 < 0.5 ? 0.45 : 0.85, ta_clamp88 < 0.5 ? 0.7 : 0.75, ta_clamp88 < 0.5 ? 0.15 : 0.2) * (1.0 - ta_sub89) + vec3(ta_clamp88 < 0.5 ? 0.85 : 0.8, ta_clamp88 < 0.5 ? 0.75 : 0.15, ta_clamp88 < 0.5 ? 0.2 : 0.05) * ta_sub89;
    highp vec3 ta_vsellt92 = ta_min86 < 1.0 ? vec3(ta_clamp88 < 0.5 ? 0.15 : 0.5, ta_clamp88 < 0.5 ? 0.35 : 0.45, ta_clamp88 < 0.5 ? 0.05 : 0.05) * (1.0 - ta_sub89) + vec3(ta_clamp88 < 0.5 ? 0.5 : 0.35, ta_clamp88 < 0.5 ? 0.45 : 0.02, ta_clamp88 < 0.5 ? 0.05 : 0.02) * ta_sub89 : (ta_min86 < 2.0 ? ta_vmix90 : ta_vmix91);
    highp vec3 ta_vscale93 = (ta_vsellt92 * (-1.0) + (ta_min86 < 1.0 ? ta_vmix90 : (ta_min86 < 2.0 ? ta_vmix91 : vec3(ta_clamp88 < 0.5 ? 0.6 : 0.9, ta_clamp88 < 0.5 ? 0.8 : 0.85, ta_clamp88 < 0.5 ? 0.3 : 0.4) * (1.0 - ta_sub89) + vec3(ta_clamp88 < 0.5 ? 0.9 : 0.9, ta_clamp88 < 0.5 ? 0.85 : 0.45, ta_clamp88 < 0.5 ? 0.4 : 0.2) * ta_sub89))) * (ta_mul85 - ta_min86);
    highp vec3 ta_rgb8 = ta_vscale93 + ta_vsellt92;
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
    /* The reference camera: perspective, eye (0, 0, 4), fov 35, onto the sphere of radius 1.
     * W is the window coordinate; along (sx, sy, -1), with q = sx^2 + sy^2,
     * (1 + q) s^2 - 2 D s + D^2 - r^2 = 0 and its discriminant r^2 - q (D^2 - r^2)
     * (a miss where negative); the eye is outside: the nearer root
     * s = (D^2 - r^2) / (D + sqrt), z = (D sqrt + r^2) / (D + sqrt). */
    highp vec3 ta_w97 = vec3(ta_px12.x * 0.03125 - 1.0, (ta_px12.y * 0.03125 - 1.0) * 1.0, 0.0);
    highp float ta_sx98 = ta_w97.x * 0.3152987888789835;
    highp float ta_sy99 = ta_w97.y * 0.3152987888789835;
    highp float ta_q100 = ta_sx98 * ta_sx98 + ta_sy99 * ta_sy99;
    highp float ta_disc101 = 1.0 - ta_q100 * 15.0;
    highp float ta_sq102 = sqrt(max(ta_disc101, 0.0));
    highp float ta_s103 = 15.0 / (4.0 + ta_sq102);
    highp vec3 ta_P95 = vec3(ta_s103 * ta_sx98, ta_s103 * ta_sy99, (4.0 * ta_sq102 + 1.0) / (4.0 + ta_sq102));
    highp float ta_hit104 = ta_disc101 < 0.0 ? 0.0 : 1.0;
    highp float ta_nx105 = ta_P95.x / 1.0;
    highp float ta_ny106 = ta_P95.y / 1.0;
    highp float ta_nz107 = ta_P95.z / 1.0;
    highp vec3 ta_c96 = ta_color(ta_P95, ntime);
    highp vec3 ta_out9;
    if (ta_hit104 > 0.5) {
        /* Lambert: ambient + (1 - ambient) max(0, N . L) */
        ta_out9 = (ta_c96 * (0.2 + 0.8 * max(0.0, ta_nx105 * (-0.48507125007266594) + ta_ny106 * 0.48507125007266594 + ta_nz107 * 0.7276068751089989)));
    } else {
        ta_out9 = vec3(0.0, 0.0, 0.0);
    }
    if (!ta_inside13)
        ta_out9 = vec3(0.0);
    fragColor = vec4(ta_srgb14(ta_out9.x), ta_srgb14(ta_out9.y), ta_srgb14(ta_out9.z), 1.0);
}
