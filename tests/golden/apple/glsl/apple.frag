#version 300 es
/* texanim fragment shader apple (exact mode: the reference noise): generated, do not edit.
 * Draws the scene's view at 64 x 64 pixels (gl_FragCoord) in linear RGB,
 * as texanim render does; set the uniform ntime (frame i of 4: ntime = i / (N - 1)). */
precision highp float;
precision highp int;
#if defined(GL_ES) && !defined(GL_FRAGMENT_PRECISION_HIGH)
#error "texanim needs highp floats in fragment shaders"
#endif

uniform highp float ntime;
out highp vec4 apple_frag;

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

highp vec3 apple_color(highp vec3 apple_P, highp float ntime)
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
    highp float apple_mul80 = 3.0 * min(max(0.77 * apple_add79, 0.0), 1.0);
    highp float apple_min81 = min(floor(apple_mul80), 2.0);
    highp float apple_mul82 = min(max(ntime, 0.0), 1.0) * 2.0;
    highp float apple_clamp83 = min(max(floor(apple_mul82), 0.0), 1.0);
    highp float apple_sub84 = apple_mul82 - apple_clamp83;
    highp vec3 apple_vmix85 = vec3(apple_clamp83 < 0.5 ? 0.3 : 0.75, apple_clamp83 < 0.5 ? 0.55 : 0.65, apple_clamp83 < 0.5 ? 0.1 : 0.1) * (1.0 - apple_sub84) + vec3(apple_clamp83 < 0.5 ? 0.75 : 0.6, apple_clamp83 < 0.5 ? 0.65 : 0.05, apple_clamp83 < 0.5 ? 0.1 : 0.03) * apple_sub84;
    highp vec3 apple_vmix86 = vec3(apple_clamp83 < 0.5 ? 0.45 : 0.85, apple_clamp83 < 0.5 ? 0.7 : 0.75, apple_clamp83 < 0.5 ? 0.15 : 0.2) * (1.0 - apple_sub84) + vec3(apple_clamp83 < 0.5 ? 0.85 : 0.8, apple_clamp83 < 0.5 ? 0.75 : 0.15, apple_clamp83 < 0.5 ? 0.2 : 0.05) * apple_sub84;
    highp vec3 apple_vsellt87 = apple_min81 < 1.0 ? vec3(apple_clamp83 < 0.5 ? 0.15 : 0.5, apple_clamp83 < 0.5 ? 0.35 : 0.45, apple_clamp83 < 0.5 ? 0.05 : 0.05) * (1.0 - apple_sub84) + vec3(apple_clamp83 < 0.5 ? 0.5 : 0.35, apple_clamp83 < 0.5 ? 0.45 : 0.02, apple_clamp83 < 0.5 ? 0.05 : 0.02) * apple_sub84 : (apple_min81 < 2.0 ? apple_vmix85 : apple_vmix86);
    highp vec3 apple_vscale88 = (apple_vsellt87 * (-1.0) + (apple_min81 < 1.0 ? apple_vmix85 : (apple_min81 < 2.0 ? apple_vmix86 : vec3(apple_clamp83 < 0.5 ? 0.6 : 0.9, apple_clamp83 < 0.5 ? 0.8 : 0.85, apple_clamp83 < 0.5 ? 0.3 : 0.4) * (1.0 - apple_sub84) + vec3(apple_clamp83 < 0.5 ? 0.9 : 0.9, apple_clamp83 < 0.5 ? 0.85 : 0.45, apple_clamp83 < 0.5 ? 0.4 : 0.2) * apple_sub84))) * (apple_mul80 - apple_min81);
    highp vec3 apple_rgb8 = apple_vscale88 + apple_vsellt87;
    return apple_rgb8;
}

void main()
{
    /* The reference camera: perspective, eye (0, 0, 4), fov 35, onto the sphere of radius 1.
     * W is the window coordinate; along (sx, sy, -1), with q = sx^2 + sy^2,
     * (1 + q) s^2 - 2 D s + D^2 - r^2 = 0 and its discriminant r^2 - q (D^2 - r^2)
     * (a miss where negative); the eye is outside: the nearer root
     * s = (D^2 - r^2) / (D + sqrt), z = (D sqrt + r^2) / (D + sqrt). */
    highp vec3 apple_w92 = vec3(gl_FragCoord.x * 0.03125 - 1.0, (gl_FragCoord.y * 0.03125 - 1.0) * 1.0, 0.0);
    highp float apple_sx93 = apple_w92.x * 0.3152987888789835;
    highp float apple_sy94 = apple_w92.y * 0.3152987888789835;
    highp float apple_q95 = apple_sx93 * apple_sx93 + apple_sy94 * apple_sy94;
    highp float apple_disc96 = 1.0 - apple_q95 * 15.0;
    highp float apple_sq97 = sqrt(max(apple_disc96, 0.0));
    highp float apple_s98 = 15.0 / (4.0 + apple_sq97);
    highp vec3 apple_P90 = vec3(apple_s98 * apple_sx93, apple_s98 * apple_sy94, (4.0 * apple_sq97 + 1.0) / (4.0 + apple_sq97));
    highp float apple_hit99 = apple_disc96 < 0.0 ? 0.0 : 1.0;
    highp float apple_nx100 = apple_P90.x / 1.0;
    highp float apple_ny101 = apple_P90.y / 1.0;
    highp float apple_nz102 = apple_P90.z / 1.0;
    highp vec3 apple_c91 = apple_color(apple_P90, ntime);
    highp vec3 apple_out9;
    if (apple_hit99 > 0.5) {
        /* Lambert: ambient + (1 - ambient) max(0, N . L) */
        apple_out9 = (apple_c91 * (0.2 + 0.8 * max(0.0, apple_nx100 * (-0.48507125007266594) + apple_ny101 * 0.48507125007266594 + apple_nz102 * 0.7276068751089989)));
    } else {
        apple_out9 = vec3(0.0, 0.0, 0.0);
    }
    apple_frag = vec4(apple_out9, 1.0);
}
