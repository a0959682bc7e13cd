/* texanim Shadertoy form lens (exact mode: the reference noise): generated, do not edit.
 * Paste into Shadertoy's Image tab as it is. The scene's 64 x 64 view is
 * fitted to iResolution; frame i of 4 shows from iTime = i / 24 s, the last
 * one held after the end.
 * Colour is sRGB-encoded, as the 8-bit PNGs of texanim render. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float lens_perm0(highp float lens_v15)
{
    highp float lens_imod16 = lens_v15 - 289.0 * floor((lens_v15 + 0.5) / 289.0);
    highp float lens_mul17 = (34.0 * lens_imod16 + 10.0) * lens_imod16;
    return lens_mul17 - 289.0 * floor((lens_mul17 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float lens_fade1(highp float lens_t19)
{
    return lens_t19 * lens_t19 * lens_t19 * (lens_t19 * (lens_t19 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float lens_lerp2(highp float lens_t21, highp float lens_a22, highp float lens_b23)
{
    return lens_a22 + lens_t21 * (lens_b23 - lens_a22);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float lens_cell3(highp float lens_v25, highp float lens_sm26)
{
    highp float lens_add27 = floor(lens_v25) + lens_sm26;
    highp float lens_sub28 = lens_add27 - 289.0 * floor(lens_add27 * 0.0034602076124567475);
    highp float lens_sellt29 = lens_sub28 < 0.0 ? lens_sub28 + 289.0 : lens_sub28;
    return lens_sellt29 < 288.5 ? lens_sellt29 : lens_sellt29 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
highp float lens_grad4(highp float lens_h31, highp float lens_x32, highp float lens_y33, highp float lens_z34)
{
    highp float lens_imod35 = lens_h31 - 16.0 * floor((lens_h31 + 0.5) / 16.0);
    highp float lens_imod36 = lens_imod35 - 2.0 * floor((lens_imod35 + 0.5) / 2.0);
    highp float lens_sellt37 = lens_imod35 < 7.5 ? lens_x32 : lens_y33;
    highp float lens_floor38 = floor(lens_imod35 * 0.5);
    highp float lens_sellt39 = lens_imod35 < 3.5 ? lens_y33 : (lens_imod35 < 11.5 ? lens_z34 : (lens_imod36 < 0.5 ? lens_x32 : lens_z34));
    return (lens_imod36 < 0.5 ? lens_sellt37 : -lens_sellt37) + (lens_floor38 - 2.0 * floor((lens_floor38 + 0.5) / 2.0) < 0.5 ? lens_sellt39 : -lens_sellt39);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
highp float lens_snoise5(highp float lens_x41, highp float lens_y42, highp float lens_z43, highp float lens_sm44)
{
    highp float lens_sub45 = lens_z43 - floor(lens_z43);
    highp float lens_sub46 = lens_y42 - floor(lens_y42);
    highp float lens_fade47 = lens_fade1(lens_sub46);
    highp float lens_sub48 = lens_x41 - floor(lens_x41);
    highp float lens_fade49 = lens_fade1(lens_sub48);
    highp float lens_cell50 = lens_cell3(lens_x41, lens_sm44);
    highp float lens_cell51 = lens_cell3(lens_y42, lens_sm44);
    highp float lens_add52 = lens_perm0(lens_cell50) + lens_cell51;
    highp float lens_cell53 = lens_cell3(lens_z43, lens_sm44);
    highp float lens_add54 = lens_perm0(lens_add52) + lens_cell53;
    highp float lens_add55 = lens_perm0(lens_cell50 + 1.0) + lens_cell51;
    highp float lens_add56 = lens_perm0(lens_add55) + lens_cell53;
    highp float lens_sub57 = lens_sub48 - 1.0;
    highp float lens_add58 = lens_perm0(lens_add52 + 1.0) + lens_cell53;
    highp float lens_sub59 = lens_sub46 - 1.0;
    highp float lens_add60 = lens_perm0(lens_add55 + 1.0) + lens_cell53;
    highp float lens_sub61 = lens_sub45 - 1.0;
    highp float lens_lerp62 = lens_lerp2(lens_fade47, lens_lerp2(lens_fade49, lens_grad4(lens_perm0(lens_add54 + 1.0), lens_sub48, lens_sub46, lens_sub61), lens_grad4(lens_perm0(lens_add56 + 1.0), lens_sub57, lens_sub46, lens_sub61)), lens_lerp2(lens_fade49, lens_grad4(lens_perm0(lens_add58 + 1.0), lens_sub48, lens_sub59, lens_sub61), lens_grad4(lens_perm0(lens_add60 + 1.0), lens_sub57, lens_sub59, lens_sub61)));
    return 0.96 * lens_lerp2(lens_fade1(lens_sub45), lens_lerp2(lens_fade47, lens_lerp2(lens_fade49, lens_grad4(lens_perm0(lens_add54), lens_sub48, lens_sub46, lens_sub45), lens_grad4(lens_perm0(lens_add56), lens_sub57, lens_sub46, lens_sub45)), lens_lerp2(lens_fade49, lens_grad4(lens_perm0(lens_add58), lens_sub48, lens_sub59, lens_sub45), lens_grad4(lens_perm0(lens_add60), lens_sub57, lens_sub59, lens_sub45))), lens_lerp62);
}

/* sin(x): x less k pi/2 in three parts (k the nearest integer to x 2/pi), then the sine or cosine polynomial by k mod 4 */
highp float lens_sin6(highp float lens_x64)
{
    highp float lens_floor65 = floor(lens_x64 * 0.6366197466850281 + 0.5);
    highp float lens_sub66 = lens_floor65 - 4.0 * floor(lens_floor65 * 0.25);
    highp float lens_sub67 = lens_x64 - lens_floor65 * 1.5703125 - lens_floor65 * 0.0004837512969970703 - lens_floor65 * 7.549790126404332e-08;
    highp float lens_mul68 = lens_sub67 * lens_sub67;
    highp float lens_add69 = lens_sub67 + lens_sub67 * lens_mul68 * (lens_mul68 * (lens_mul68 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    highp float lens_add70 = 1.0 - lens_mul68 * 0.5 + lens_mul68 * lens_mul68 * (lens_mul68 * (lens_mul68 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return lens_sub66 < 0.5 ? lens_add69 : (lens_sub66 < 1.5 ? lens_add70 : (lens_sub66 < 2.5 ? -lens_add69 : -lens_add70));
}

highp vec3 lens_color(highp vec3 lens_P, highp float ntime)
{
    highp vec3 lens_vadd72 = lens_P + lens_P * (sqrt(lens_P.x * lens_P.x + lens_P.y * lens_P.y + lens_P.z * lens_P.z) < 0.5 ? 2.0 : 1.0) * ntime;
    highp vec3 lens_vadd73 = lens_vadd72 * 1.2 + vec3(0.0, 0.0, 0.37);
    highp vec3 lens_vscale74 = lens_vadd73 * 2.0;
    highp vec3 lens_vscale75 = lens_vadd73 * 4.0;
    highp float lens_add76 = abs(lens_snoise5(lens_vadd73.x, lens_vadd73.y, lens_vadd73.z, 0.0)) + 0.5 * abs(lens_snoise5(lens_vscale74.x, lens_vscale74.y, lens_vscale74.z, 1.0)) + 0.25 * abs(lens_snoise5(lens_vscale75.x, lens_vscale75.y, lens_vscale75.z, 2.0));
    highp vec3 lens_vscale77 = lens_vadd73 * 8.0;
    highp float lens_add78 = 0.5 + 0.5 * lens_sin6(min(max(5.0 * (lens_vadd72.x * vec3(1.0, 0.3, 0.0).x + lens_vadd72.y * vec3(1.0, 0.3, 0.0).y + lens_vadd72.z * vec3(1.0, 0.3, 0.0).z + 0.5 * (lens_add76 + 0.125 * abs(lens_snoise5(lens_vscale77.x, lens_vscale77.y, lens_vscale77.z, 3.0)))), (-1e+15)), 1e+15));
    highp float lens_mul79 = 3.0 * min(max(lens_add78, 0.0), 1.0);
    highp float lens_min80 = min(floor(lens_mul79), 2.0);
    highp vec3 lens_vsellt81 = lens_min80 < 1.0 ? vec3(0.05, 0.05, 0.12) : (lens_min80 < 2.0 ? vec3(0.05, 0.05, 0.12) : vec3(0.3, 0.35, 0.6));
    highp vec3 lens_vscale82 = lens_vsellt81 * (-0.5);
    highp vec3 lens_vsellt83 = lens_min80 < 1.0 ? vec3(0.05, 0.05, 0.12) : (lens_min80 < 2.0 ? vec3(0.3, 0.35, 0.6) : vec3(0.85, 0.85, 0.8));
    highp vec3 lens_vsellt84 = lens_min80 < 1.0 ? vec3(0.3, 0.35, 0.6) : (lens_min80 < 2.0 ? vec3(0.85, 0.85, 0.8) : vec3(0.95, 0.75, 0.4));
    highp vec3 lens_vsellt85 = lens_min80 < 1.0 ? vec3(0.85, 0.85, 0.8) : vec3(0.95, 0.75, 0.4);
    highp float lens_sub86 = lens_mul79 - lens_min80;
    highp vec3 lens_vscale87 = ((lens_vscale82 + lens_vsellt83 * 1.5 + lens_vsellt84 * (-1.5) + lens_vsellt85 * 0.5) * lens_sub86 + (lens_vsellt81 + lens_vsellt83 * (-2.5) + lens_vsellt84 * 2.0 + lens_vsellt85 * (-0.5))) * lens_sub86;
    highp vec3 lens_rgb8 = (lens_vscale87 + (lens_vscale82 + lens_vsellt84 * 0.5)) * lens_sub86 + lens_vsellt83;
    return lens_rgb8;
}

highp float lens_srgb14(highp float v)
{
    v = min(max(v, 0.0), 1.0);
    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    highp float lens_frame10 = floor(iTime * 24.0);
    highp float ntime = min(max(lens_frame10, 0.0), 3.0) / 3.0;
    highp float lens_scale11 = min(iResolution.x / 64.0, iResolution.y / 64.0);
    highp vec2 lens_px12 = (fragCoord - 0.5 * (iResolution.xy - lens_scale11 * vec2(64.0, 64.0))) / lens_scale11;
    bool lens_inside13 = lens_px12.x >= 0.0 && lens_px12.y >= 0.0 && lens_px12.x <= 64.0 && lens_px12.y <= 64.0;
    /* The reference camera: orthographic, down -z onto the plane z = 0;
     * the texture point is the pixel centre on the view window. */
    highp vec3 lens_w91 = vec3((-1.0) + lens_px12.x * 0.03125, (-1.0) + lens_px12.y * 0.03125, 0.0);
    highp vec3 lens_P89 = vec3(lens_w91.x, lens_w91.y, 0.0);
    highp vec3 lens_c90 = lens_color(lens_P89, ntime);
    highp vec3 lens_out9;
    lens_out9 = lens_c90;
    if (!lens_inside13)
        lens_out9 = vec3(0.0);
    fragColor = vec4(lens_srgb14(lens_out9.x), lens_srgb14(lens_out9.y), lens_srgb14(lens_out9.z), 1.0);
}
