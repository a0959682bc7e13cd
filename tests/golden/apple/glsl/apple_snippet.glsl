/* texanim GLSL snippet apple (exact mode: the reference noise): generated, do not edit.
 * GLSL ES 3.00 or GLSL 3.30: paste at file scope, then call
 *   highp float apple_value(highp vec3 P, highp float ntime)  the texture value
 *   highp vec3  apple_color(highp vec3 P, highp float ntime)  its linear RGB colour
 * with ntime the normalised time in [0,1]. Every name starts with apple_; the
 * exposed parameters are uniforms the host sets. Needs highp floats. */

#if defined(GL_ES) && !defined(GL_FRAGMENT_PRECISION_HIGH)
#error "texanim needs highp floats in fragment shaders"
#endif

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float apple_perm0(highp float apple_v10)
{
    highp float apple_imod11 = apple_v10 - 289.0 * floor((apple_v10 + 0.5) / 289.0);
    highp float apple_mul12 = (34.0 * apple_imod11 + 10.0) * apple_imod11;
    return apple_mul12 - 289.0 * floor((apple_mul12 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float apple_fade1(highp float apple_t14)
{
    return apple_t14 * apple_t14 * apple_t14 * (apple_t14 * (apple_t14 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float apple_lerp2(highp float apple_t16, highp float apple_a17, highp float apple_b18)
{
    return apple_a17 + apple_t16 * (apple_b18 - apple_a17);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float apple_cell3(highp float apple_v20, highp float apple_sm21)
{
    highp float apple_add22 = floor(apple_v20) + apple_sm21;
    highp float apple_sub23 = apple_add22 - 289.0 * floor(apple_add22 * 0.0034602076124567475);
    highp float apple_sellt24 = apple_sub23 < 0.0 ? apple_sub23 + 289.0 : apple_sub23;
    return apple_sellt24 < 288.5 ? apple_sellt24 : apple_sellt24 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
highp float apple_grad4(highp float apple_h26, highp float apple_x27, highp float apple_y28, highp float apple_z29)
{
    highp float apple_imod30 = apple_h26 - 16.0 * floor((apple_h26 + 0.5) / 16.0);
    highp float apple_imod31 = apple_imod30 - 2.0 * floor((apple_imod30 + 0.5) / 2.0);
    highp float apple_sellt32 = apple_imod30 < 7.5 ? apple_x27 : apple_y28;
    highp float apple_floor33 = floor(apple_imod30 * 0.5);
    highp float apple_sellt34 = apple_imod30 < 3.5 ? apple_y28 : (apple_imod30 < 11.5 ? apple_z29 : (apple_imod31 < 0.5 ? apple_x27 : apple_z29));
    return (apple_imod31 < 0.5 ? apple_sellt32 : -apple_sellt32) + (apple_floor33 - 2.0 * floor((apple_floor33 + 0.5) / 2.0) < 0.5 ? apple_sellt34 : -apple_sellt34);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
highp float apple_snoise5(highp float apple_x36, highp float apple_y37, highp float apple_z38, highp float apple_sm39)
{
    highp float apple_sub40 = apple_z38 - floor(apple_z38);
    highp float apple_sub41 = apple_y37 - floor(apple_y37);
    highp float apple_fade42 = apple_fade1(apple_sub41);
    highp float apple_sub43 = apple_x36 - floor(apple_x36);
    highp float apple_fade44 = apple_fade1(apple_sub43);
    highp float apple_cell45 = apple_cell3(apple_x36, apple_sm39);
    highp float apple_cell46 = apple_cell3(apple_y37, apple_sm39);
    highp float apple_add47 = apple_perm0(apple_cell45) + apple_cell46;
    highp float apple_cell48 = apple_cell3(apple_z38, apple_sm39);
    highp float apple_add49 = apple_perm0(apple_add47) + apple_cell48;
    highp float apple_add50 = apple_perm0(apple_cell45 + 1.0) + apple_cell46;
    highp float apple_add51 = apple_perm0(apple_add50) + apple_cell48;
    highp float apple_sub52 = apple_sub43 - 1.0;
    highp float apple_add53 = apple_perm0(apple_add47 + 1.0) + apple_cell48;
    highp float apple_sub54 = apple_sub41 - 1.0;
    highp float apple_add55 = apple_perm0(apple_add50 + 1.0) + apple_cell48;
    highp float apple_sub56 = apple_sub40 - 1.0;
    highp float apple_lerp57 = apple_lerp2(apple_fade42, apple_lerp2(apple_fade44, apple_grad4(apple_perm0(apple_add49 + 1.0), apple_sub43, apple_sub41, apple_sub56), apple_grad4(apple_perm0(apple_add51 + 1.0), apple_sub52, apple_sub41, apple_sub56)), apple_lerp2(apple_fade44, apple_grad4(apple_perm0(apple_add53 + 1.0), apple_sub43, apple_sub54, apple_sub56), apple_grad4(apple_perm0(apple_add55 + 1.0), apple_sub52, apple_sub54, apple_sub56)));
    return 0.96 * apple_lerp2(apple_fade1(apple_sub40), apple_lerp2(apple_fade42, apple_lerp2(apple_fade44, apple_grad4(apple_perm0(apple_add49), apple_sub43, apple_sub41, apple_sub40), apple_grad4(apple_perm0(apple_add51), apple_sub52, apple_sub41, apple_sub40)), apple_lerp2(apple_fade44, apple_grad4(apple_perm0(apple_add53), apple_sub43, apple_sub54, apple_sub40), apple_grad4(apple_perm0(apple_add55), apple_sub52, apple_sub54, apple_sub40))), apple_lerp57);
}

/* sin(x): x less k pi/2 in three parts (k the nearest integer to x 2/pi), then the sine or cosine polynomial by k mod 4 */
highp float apple_sin6(highp float apple_x59)
{
    highp float apple_floor60 = floor(apple_x59 * 0.6366197466850281 + 0.5);
    highp float apple_sub61 = apple_floor60 - 4.0 * floor(apple_floor60 * 0.25);
    highp float apple_sub62 = apple_x59 - apple_floor60 * 1.5703125 - apple_floor60 * 0.0004837512969970703 - apple_floor60 * 7.549790126404332e-08;
    highp float apple_mul63 = apple_sub62 * apple_sub62;
    highp float apple_add64 = apple_sub62 + apple_sub62 * apple_mul63 * (apple_mul63 * (apple_mul63 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    highp float apple_add65 = 1.0 - apple_mul63 * 0.5 + apple_mul63 * apple_mul63 * (apple_mul63 * (apple_mul63 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return apple_sub61 < 0.5 ? apple_add64 : (apple_sub61 < 1.5 ? apple_add65 : (apple_sub61 < 2.5 ? -apple_add64 : -apple_add65));
}

highp float apple_value(highp vec3 apple_P, highp float ntime)
{
    highp vec3 apple_vadd67 = apple_P * 2.5 + vec3(0.5, 0.2, 0.37);
    highp vec3 apple_vscale68 = apple_vadd67 * 2.0;
    highp vec3 apple_vscale69 = apple_vadd67 * 4.0;
    highp float apple_add70 = apple_snoise5(apple_vadd67.x, apple_vadd67.y, apple_vadd67.z, 0.0) + 0.5 * apple_snoise5(apple_vscale68.x, apple_vscale68.y, apple_vscale68.z, 1.0) + 0.25 * apple_snoise5(apple_vscale69.x, apple_vscale69.y, apple_vscale69.z, 2.0);
    highp vec3 apple_vscale71 = apple_vadd67 * 8.0;
    highp vec3 apple_vscale72 = apple_vadd67 * 16.0;
    highp vec3 apple_vadd73 = apple_P * 3.0 + vec3(0.0, 0.0, 0.11);
    highp vec3 apple_vscale74 = apple_vadd73 * 2.0;
    highp vec3 apple_vscale75 = apple_vadd73 * 4.0;
    highp float apple_add76 = abs(apple_snoise5(apple_vadd73.x, apple_vadd73.y, apple_vadd73.z, 0.0)) + 0.5 * abs(apple_snoise5(apple_vscale74.x, apple_vscale74.y, apple_vscale74.z, 1.0)) + 0.25 * abs(apple_snoise5(apple_vscale75.x, apple_vscale75.y, apple_vscale75.z, 2.0));
    highp vec3 apple_vscale77 = apple_vadd73 * 8.0;
    highp float apple_add78 = 0.5 + 0.5 * apple_sin6(min(max(14.0 * (apple_P.x * vec3(0.0, 1.0, 0.0).x + apple_P.y * vec3(0.0, 1.0, 0.0).y + apple_P.z * vec3(0.0, 1.0, 0.0).z + 0.3 * (apple_add76 + 0.125 * abs(apple_snoise5(apple_vscale77.x, apple_vscale77.y, apple_vscale77.z, 3.0)))), (-1e+15)), 1e+15));
    highp float apple_add79 = 0.5 + 0.6 * (apple_add70 + 0.125 * apple_snoise5(apple_vscale71.x, apple_vscale71.y, apple_vscale71.z, 3.0) + 0.0625 * apple_snoise5(apple_vscale72.x, apple_vscale72.y, apple_vscale72.z, 4.0)) + 0.3 * apple_add78;
    highp float apple_v7 = 0.77 * apple_add79;
    return apple_v7;
}

highp vec3 apple_color(highp vec3 apple_P, highp float ntime)
{
    highp vec3 apple_vadd81 = apple_P * 2.5 + vec3(0.5, 0.2, 0.37);
    highp vec3 apple_vscale82 = apple_vadd81 * 2.0;
    highp vec3 apple_vscale83 = apple_vadd81 * 4.0;
    highp float apple_add84 = apple_snoise5(apple_vadd81.x, apple_vadd81.y, apple_vadd81.z, 0.0) + 0.5 * apple_snoise5(apple_vscale82.x, apple_vscale82.y, apple_vscale82.z, 1.0) + 0.25 * apple_snoise5(apple_vscale83.x, apple_vscale83.y, apple_vscale83.z, 2.0);
    highp vec3 apple_vscale85 = apple_vadd81 * 8.0;
    highp vec3 apple_vscale86 = apple_vadd81 * 16.0;
    highp vec3 apple_vadd87 = apple_P * 3.0 + vec3(0.0, 0.0, 0.11);
    highp vec3 apple_vscale88 = apple_vadd87 * 2.0;
    highp vec3 apple_vscale89 = apple_vadd87 * 4.0;
    highp float apple_add90 = abs(apple_snoise5(apple_vadd87.x, apple_vadd87.y, apple_vadd87.z, 0.0)) + 0.5 * abs(apple_snoise5(apple_vscale88.x, apple_vscale88.y, apple_vscale88.z, 1.0)) + 0.25 * abs(apple_snoise5(apple_vscale89.x, apple_vscale89.y, apple_vscale89.z, 2.0));
    highp vec3 apple_vscale91 = apple_vadd87 * 8.0;
    highp float apple_add92 = 0.5 + 0.5 * apple_sin6(min(max(14.0 * (apple_P.x * vec3(0.0, 1.0, 0.0).x + apple_P.y * vec3(0.0, 1.0, 0.0).y + apple_P.z * vec3(0.0, 1.0, 0.0).z + 0.3 * (apple_add90 + 0.125 * abs(apple_snoise5(apple_vscale91.x, apple_vscale91.y, apple_vscale91.z, 3.0)))), (-1e+15)), 1e+15));
    highp float apple_add93 = 0.5 + 0.6 * (apple_add84 + 0.125 * apple_snoise5(apple_vscale85.x, apple_vscale85.y, apple_vscale85.z, 3.0) + 0.0625 * apple_snoise5(apple_vscale86.x, apple_vscale86.y, apple_vscale86.z, 4.0)) + 0.3 * apple_add92;
    highp float apple_mul94 = 3.0 * min(max(0.77 * apple_add93, 0.0), 1.0);
    highp float apple_min95 = min(floor(apple_mul94), 2.0);
    highp float apple_mul96 = min(max(ntime, 0.0), 1.0) * 2.0;
    highp float apple_clamp97 = min(max(floor(apple_mul96), 0.0), 1.0);
    highp float apple_sub98 = apple_mul96 - apple_clamp97;
    highp vec3 apple_vmix99 = vec3(apple_clamp97 < 0.5 ? 0.3 : 0.75, apple_clamp97 < 0.5 ? 0.55 : 0.65, apple_clamp97 < 0.5 ? 0.1 : 0.1) * (1.0 - apple_sub98) + vec3(apple_clamp97 < 0.5 ? 0.75 : 0.6, apple_clamp97 < 0.5 ? 0.65 : 0.05, apple_clamp97 < 0.5 ? 0.1 : 0.03) * apple_sub98;
    highp vec3 apple_vmix100 = vec3(apple_clamp97 < 0.5 ? 0.45 : 0.85, apple_clamp97 < 0.5 ? 0.7 : 0.75, apple_clamp97 < 0.5 ? 0.15 : 0.2) * (1.0 - apple_sub98) + vec3(apple_clamp97 < 0.5 ? 0.85 : 0.8, apple_clamp97 < 0.5 ? 0.75 : 0.15, apple_clamp97 < 0.5 ? 0.2 : 0.05) * apple_sub98;
    highp vec3 apple_vsellt101 = apple_min95 < 1.0 ? vec3(apple_clamp97 < 0.5 ? 0.15 : 0.5, apple_clamp97 < 0.5 ? 0.35 : 0.45, apple_clamp97 < 0.5 ? 0.05 : 0.05) * (1.0 - apple_sub98) + vec3(apple_clamp97 < 0.5 ? 0.5 : 0.35, apple_clamp97 < 0.5 ? 0.45 : 0.02, apple_clamp97 < 0.5 ? 0.05 : 0.02) * apple_sub98 : (apple_min95 < 2.0 ? apple_vmix99 : apple_vmix100);
    highp vec3 apple_vscale102 = (apple_vsellt101 * (-1.0) + (apple_min95 < 1.0 ? apple_vmix99 : (apple_min95 < 2.0 ? apple_vmix100 : vec3(apple_clamp97 < 0.5 ? 0.6 : 0.9, apple_clamp97 < 0.5 ? 0.8 : 0.85, apple_clamp97 < 0.5 ? 0.3 : 0.4) * (1.0 - apple_sub98) + vec3(apple_clamp97 < 0.5 ? 0.9 : 0.9, apple_clamp97 < 0.5 ? 0.85 : 0.45, apple_clamp97 < 0.5 ? 0.4 : 0.2) * apple_sub98))) * (apple_mul94 - apple_min95);
    highp vec3 apple_rgb8 = apple_vscale102 + apple_vsellt101;
    return apple_rgb8;
}

