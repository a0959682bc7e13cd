#version 300 es
/* texanim fragment shader lens (exact mode: the reference noise): generated, do not edit.
 * Draws the scene's view at 64 x 64 pixels (gl_FragCoord) in linear RGB,
 * as texanim render does; set the uniform ntime (frame i of 4: ntime = i / (N - 1)). */
precision highp float;
precision highp int;
#if defined(GL_ES) && !defined(GL_FRAGMENT_PRECISION_HIGH)
#error "texanim needs highp floats in fragment shaders"
#endif

uniform highp float ntime;
out highp vec4 lens_frag;

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float lens_perm0(highp float lens_v10)
{
    highp float lens_imod11 = lens_v10 - 289.0 * floor((lens_v10 + 0.5) / 289.0);
    highp float lens_mul12 = (34.0 * lens_imod11 + 10.0) * lens_imod11;
    return lens_mul12 - 289.0 * floor((lens_mul12 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float lens_fade1(highp float lens_t14)
{
    return lens_t14 * lens_t14 * lens_t14 * (lens_t14 * (lens_t14 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float lens_lerp2(highp float lens_t16, highp float lens_a17, highp float lens_b18)
{
    return lens_a17 + lens_t16 * (lens_b18 - lens_a17);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float lens_cell3(highp float lens_v20, highp float lens_sm21)
{
    highp float lens_add22 = floor(lens_v20) + lens_sm21;
    highp float lens_sub23 = lens_add22 - 289.0 * floor(lens_add22 * 0.0034602076124567475);
    highp float lens_sellt24 = lens_sub23 < 0.0 ? lens_sub23 + 289.0 : lens_sub23;
    return lens_sellt24 < 288.5 ? lens_sellt24 : lens_sellt24 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
highp float lens_grad4(highp float lens_h26, highp float lens_x27, highp float lens_y28, highp float lens_z29)
{
    highp float lens_imod30 = lens_h26 - 16.0 * floor((lens_h26 + 0.5) / 16.0);
    highp float lens_imod31 = lens_imod30 - 2.0 * floor((lens_imod30 + 0.5) / 2.0);
    highp float lens_sellt32 = lens_imod30 < 7.5 ? lens_x27 : lens_y28;
    highp float lens_floor33 = floor(lens_imod30 * 0.5);
    highp float lens_sellt34 = lens_imod30 < 3.5 ? lens_y28 : (lens_imod30 < 11.5 ? lens_z29 : (lens_imod31 < 0.5 ? lens_x27 : lens_z29));
    return (lens_imod31 < 0.5 ? lens_sellt32 : -lens_sellt32) + (lens_floor33 - 2.0 * floor((lens_floor33 + 0.5) / 2.0) < 0.5 ? lens_sellt34 : -lens_sellt34);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
highp float lens_snoise5(highp float lens_x36, highp float lens_y37, highp float lens_z38, highp float lens_sm39)
{
    highp float lens_sub40 = lens_z38 - floor(lens_z38);
    highp float lens_sub41 = lens_y37 - floor(lens_y37);
    highp float lens_fade42 = lens_fade1(lens_sub41);
    highp float lens_sub43 = lens_x36 - floor(lens_x36);
    highp float lens_fade44 = lens_fade1(lens_sub43);
    highp float lens_cell45 = lens_cell3(lens_x36, lens_sm39);
    highp float lens_cell46 = lens_cell3(lens_y37, lens_sm39);
    highp float lens_add47 = lens_perm0(lens_cell45) + lens_cell46;
    highp float lens_cell48 = lens_cell3(lens_z38, lens_sm39);
    highp float lens_add49 = lens_perm0(lens_add47) + lens_cell48;
    highp float lens_add50 = lens_perm0(lens_cell45 + 1.0) + lens_cell46;
    highp float lens_add51 = lens_perm0(lens_add50) + lens_cell48;
    highp float lens_sub52 = lens_sub43 - 1.0;
    highp float lens_add53 = lens_perm0(lens_add47 + 1.0) + lens_cell48;
    highp float lens_sub54 = lens_sub41 - 1.0;
    highp float lens_add55 = lens_perm0(lens_add50 + 1.0) + lens_cell48;
    highp float lens_sub56 = lens_sub40 - 1.0;
    highp float lens_lerp57 = lens_lerp2(lens_fade42, lens_lerp2(lens_fade44, lens_grad4(lens_perm0(lens_add49 + 1.0), lens_sub43, lens_sub41, lens_sub56), lens_grad4(lens_perm0(lens_add51 + 1.0), lens_sub52, lens_sub41, lens_sub56)), lens_lerp2(lens_fade44, lens_grad4(lens_perm0(lens_add53 + 1.0), lens_sub43, lens_sub54, lens_sub56), lens_grad4(lens_perm0(lens_add55 + 1.0), lens_sub52, lens_sub54, lens_sub56)));
    return 0.96 * lens_lerp2(lens_fade1(lens_sub40), lens_lerp2(lens_fade42, lens_lerp2(lens_fade44, lens_grad4(lens_perm0(lens_add49), lens_sub43, lens_sub41, lens_sub40), lens_grad4(lens_perm0(lens_add51), lens_sub52, lens_sub41, lens_sub40)), lens_lerp2(lens_fade44, lens_grad4(lens_perm0(lens_add53), lens_sub43, lens_sub54, lens_sub40), lens_grad4(lens_perm0(lens_add55), lens_sub52, lens_sub54, lens_sub40))), lens_lerp57);
}

/* sin(x): x less k pi/2 in three parts (k the nearest integer to x 2/pi), then the sine or cosine polynomial by k mod 4 */
highp float lens_sin6(highp float lens_x59)
{
    highp float lens_floor60 = floor(lens_x59 * 0.6366197466850281 + 0.5);
    highp float lens_sub61 = lens_floor60 - 4.0 * floor(lens_floor60 * 0.25);
    highp float lens_sub62 = lens_x59 - lens_floor60 * 1.5703125 - lens_floor60 * 0.0004837512969970703 - lens_floor60 * 7.549790126404332e-08;
    highp float lens_mul63 = lens_sub62 * lens_sub62;
    highp float lens_add64 = lens_sub62 + lens_sub62 * lens_mul63 * (lens_mul63 * (lens_mul63 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    highp float lens_add65 = 1.0 - lens_mul63 * 0.5 + lens_mul63 * lens_mul63 * (lens_mul63 * (lens_mul63 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return lens_sub61 < 0.5 ? lens_add64 : (lens_sub61 < 1.5 ? lens_add65 : (lens_sub61 < 2.5 ? -lens_add64 : -lens_add65));
}

highp vec3 lens_color(highp vec3 lens_P, highp float ntime)
{
    highp vec3 lens_vadd67 = lens_P + lens_P * (sqrt(lens_P.x * lens_P.x + lens_P.y * lens_P.y + lens_P.z * lens_P.z) < 0.5 ? 2.0 : 1.0) * ntime;
    highp vec3 lens_vadd68 = lens_vadd67 * 1.2 + vec3(0.0, 0.0, 0.37);
    highp vec3 lens_vscale69 = lens_vadd68 * 2.0;
    highp vec3 lens_vscale70 = lens_vadd68 * 4.0;
    highp float lens_add71 = abs(lens_snoise5(lens_vadd68.x, lens_vadd68.y, lens_vadd68.z, 0.0)) + 0.5 * abs(lens_snoise5(lens_vscale69.x, lens_vscale69.y, lens_vscale69.z, 1.0)) + 0.25 * abs(lens_snoise5(lens_vscale70.x, lens_vscale70.y, lens_vscale70.z, 2.0));
    highp vec3 lens_vscale72 = lens_vadd68 * 8.0;
    highp float lens_add73 = 0.5 + 0.5 * lens_sin6(min(max(5.0 * (lens_vadd67.x * vec3(1.0, 0.3, 0.0).x + lens_vadd67.y * vec3(1.0, 0.3, 0.0).y + lens_vadd67.z * vec3(1.0, 0.3, 0.0).z + 0.5 * (lens_add71 + 0.125 * abs(lens_snoise5(lens_vscale72.x, lens_vscale72.y, lens_vscale72.z, 3.0)))), (-1e+15)), 1e+15));
    highp float lens_mul74 = 3.0 * min(max(lens_add73, 0.0), 1.0);
    highp float lens_min75 = min(floor(lens_mul74), 2.0);
    highp vec3 lens_vsellt76 = lens_min75 < 1.0 ? vec3(0.05, 0.05, 0.12) : (lens_min75 < 2.0 ? vec3(0.05, 0.05, 0.12) : vec3(0.3, 0.35, 0.6));
    highp vec3 lens_vscale77 = lens_vsellt76 * (-0.5);
    highp vec3 lens_vsellt78 = lens_min75 < 1.0 ? vec3(0.05, 0.05, 0.12) : (lens_min75 < 2.0 ? vec3(0.3, 0.35, 0.6) : vec3(0.85, 0.85, 0.8));
    highp vec3 lens_vsellt79 = lens_min75 < 1.0 ? vec3(0.3, 0.35, 0.6) : (lens_min75 < 2.0 ? vec3(0.85, 0.85, 0.8) : vec3(0.95, 0.75, 0.4));
    highp vec3 lens_vsellt80 = lens_min75 < 1.0 ? vec3(0.85, 0.85, 0.8) : vec3(0.95, 0.75, 0.4);
    highp float lens_sub81 = lens_mul74 - lens_min75;
    highp vec3 lens_vscale82 = ((lens_vscale77 + lens_vsellt78 * 1.5 + lens_vsellt79 * (-1.5) + lens_vsellt80 * 0.5) * lens_sub81 + (lens_vsellt76 + lens_vsellt78 * (-2.5) + lens_vsellt79 * 2.0 + lens_vsellt80 * (-0.5))) * lens_sub81;
    highp vec3 lens_rgb8 = (lens_vscale82 + (lens_vscale77 + lens_vsellt79 * 0.5)) * lens_sub81 + lens_vsellt78;
    return lens_rgb8;
}

void main()
{
    /* The reference camera: orthographic, down -z onto the plane z = 0;
     * the texture point is the pixel centre on the view window. */
    highp vec3 lens_w86 = vec3((-1.0) + gl_FragCoord.x * 0.03125, (-1.0) + gl_FragCoord.y * 0.03125, 0.0);
    highp vec3 lens_P84 = vec3(lens_w86.x, lens_w86.y, 0.0);
    highp vec3 lens_c85 = lens_color(lens_P84, ntime);
    highp vec3 lens_out9;
    lens_out9 = lens_c85;
    lens_frag = vec4(lens_out9, 1.0);
}
