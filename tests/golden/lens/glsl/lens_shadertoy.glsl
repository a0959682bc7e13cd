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
    highp vec3 ta_vadd72 = ta_P + ta_P * (sqrt(ta_P.x * ta_P.x + ta_P.y * ta_P.y + ta_P.z * ta_P.z) < 0.5 ? 2.0 : 1.0) * ntime;
    highp vec3 ta_vadd73 = ta_vadd72 * 1.2 + vec3(0.0, 0.0, 0.37);
    highp vec3 ta_vscale74 = ta_vadd73 * 2.0;
    highp vec3 ta_vscale75 = ta_vadd73 * 4.0;
    highp float ta_add76 = abs(ta_snoise5(ta_vadd73.x, ta_vadd73.y, ta_vadd73.z, 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale74.x, ta_vscale74.y, ta_vscale74.z, 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale75.x, ta_vscale75.y, ta_vscale75.z, 2.0));
    highp vec3 ta_vscale77 = ta_vadd73 * 8.0;
    highp float ta_add78 = 0.5 + 0.5 * ta_sin6(min(max(5.0 * (ta_vadd72.x * vec3(1.0, 0.3, 0.0).x + ta_vadd72.y * vec3(1.0, 0.3, 0.0).y + ta_vadd72.z * vec3(1.0, 0.3, 0.0).z + 0.5 * (ta_add76 + 0.125 * abs(ta_snoise5(ta_vscale77.x, ta_vscale77.y, ta_vscale77.z, 3.0)))), (-1e+15)), 1e+15));
    highp float ta_mul79 = 3.0 * min(max(ta_add78, 0.0), 1.0);
    highp float ta_min80 = min(floor(ta_mul79), 2.0);
    highp vec3 ta_vsellt81 = ta_min80 < 1.0 ? vec3(0.05, 0.05, 0.12) : (ta_min80 < 2.0 ? vec3(0.05, 0.05, 0.12) : vec3(0.3, 0.35, 0.6));
    highp vec3 ta_vscale82 = ta_vsellt81 * (-0.5);
    highp vec3 ta_vsellt83 = ta_min80 < 1.0 ? vec3(0.05, 0.05, 0.12) : (ta_min80 < 2.0 ? vec3(0.3, 0.35, 0.6) : vec3(0.85, 0.85, 0.8));
    highp vec3 ta_vsellt84 = ta_min80 < 1.0 ? vec3(0.3, 0.35, 0.6) : (ta_min80 < 2.0 ? vec3(0.85, 0.85, 0.8) : vec3(0.95, 0.75, 0.4));
    highp vec3 ta_vsellt85 = ta_min80 < 1.0 ? vec3(0.85, 0.85, 0.8) : vec3(0.95, 0.75, 0.4);
    highp float ta_sub86 = ta_mul79 - ta_min80;
    highp vec3 ta_vscale87 = ((ta_vscale82 + ta_vsellt83 * 1.5 + ta_vsellt84 * (-1.5) + ta_vsellt85 * 0.5) * ta_sub86 + (ta_vsellt81 + ta_vsellt83 * (-2.5) + ta_vsellt84 * 2.0 + ta_vsellt85 * (-0.5))) * ta_sub86;
    highp vec3 ta_rgb8 = (ta_vscale87 + (ta_vscale82 + ta_vsellt84 * 0.5)) * ta_sub86 + ta_vsellt83;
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
    /* The reference camera: orthographic, down -z onto the plane z = 0;
     * the texture point is the pixel centre on the view window. */
    highp vec3 ta_w91 = vec3((-1.0) + ta_px12.x * 0.03125, (-1.0) + ta_px12.y * 0.03125, 0.0);
    highp vec3 ta_P89 = vec3(ta_w91.x, ta_w91.y, 0.0);
    highp vec3 ta_c90 = ta_color(ta_P89, ntime);
    highp vec3 ta_out9;
    ta_out9 = ta_c90;
    if (!ta_inside13)
        ta_out9 = vec3(0.0);
    fragColor = vec4(ta_srgb14(ta_out9.x), ta_srgb14(ta_out9.y), ta_srgb14(ta_out9.z), 1.0);
}
