/* texanim Shadertoy form smoke (exact mode: the reference noise): generated, do not edit.
 * Paste into Shadertoy's Image tab as it is. The scene's 64 x 64 view is
 * fitted to iResolution; frame i of 4 shows from iTime = i / 24 s, the last
 * one held after the end.
 * Colour is sRGB-encoded, as the 8-bit PNGs of texanim render. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float smoke_perm0(highp float smoke_v16)
{
    highp float smoke_imod17 = smoke_v16 - 289.0 * floor((smoke_v16 + 0.5) / 289.0);
    highp float smoke_mul18 = (34.0 * smoke_imod17 + 10.0) * smoke_imod17;
    return smoke_mul18 - 289.0 * floor((smoke_mul18 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float smoke_fade1(highp float smoke_t20)
{
    return smoke_t20 * smoke_t20 * smoke_t20 * (smoke_t20 * (smoke_t20 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float smoke_lerp2(highp float smoke_t22, highp float smoke_a23, highp float smoke_b24)
{
    return smoke_a23 + smoke_t22 * (smoke_b24 - smoke_a23);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float smoke_cell3(highp float smoke_v26, highp float smoke_sm27)
{
    highp float smoke_add28 = floor(smoke_v26) + smoke_sm27;
    highp float smoke_sub29 = smoke_add28 - 289.0 * floor(smoke_add28 * 0.0034602076124567475);
    highp float smoke_sellt30 = smoke_sub29 < 0.0 ? smoke_sub29 + 289.0 : smoke_sub29;
    return smoke_sellt30 < 288.5 ? smoke_sellt30 : smoke_sellt30 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
highp float smoke_grad4(highp float smoke_h32, highp float smoke_x33, highp float smoke_y34, highp float smoke_z35)
{
    highp float smoke_imod36 = smoke_h32 - 16.0 * floor((smoke_h32 + 0.5) / 16.0);
    highp float smoke_imod37 = smoke_imod36 - 2.0 * floor((smoke_imod36 + 0.5) / 2.0);
    highp float smoke_sellt38 = smoke_imod36 < 7.5 ? smoke_x33 : smoke_y34;
    highp float smoke_floor39 = floor(smoke_imod36 * 0.5);
    highp float smoke_sellt40 = smoke_imod36 < 3.5 ? smoke_y34 : (smoke_imod36 < 11.5 ? smoke_z35 : (smoke_imod37 < 0.5 ? smoke_x33 : smoke_z35));
    return (smoke_imod37 < 0.5 ? smoke_sellt38 : -smoke_sellt38) + (smoke_floor39 - 2.0 * floor((smoke_floor39 + 0.5) / 2.0) < 0.5 ? smoke_sellt40 : -smoke_sellt40);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
highp float smoke_snoise5(highp float smoke_x42, highp float smoke_y43, highp float smoke_z44, highp float smoke_sm45)
{
    highp float smoke_sub46 = smoke_z44 - floor(smoke_z44);
    highp float smoke_sub47 = smoke_y43 - floor(smoke_y43);
    highp float smoke_fade48 = smoke_fade1(smoke_sub47);
    highp float smoke_sub49 = smoke_x42 - floor(smoke_x42);
    highp float smoke_fade50 = smoke_fade1(smoke_sub49);
    highp float smoke_cell51 = smoke_cell3(smoke_x42, smoke_sm45);
    highp float smoke_cell52 = smoke_cell3(smoke_y43, smoke_sm45);
    highp float smoke_add53 = smoke_perm0(smoke_cell51) + smoke_cell52;
    highp float smoke_cell54 = smoke_cell3(smoke_z44, smoke_sm45);
    highp float smoke_add55 = smoke_perm0(smoke_add53) + smoke_cell54;
    highp float smoke_add56 = smoke_perm0(smoke_cell51 + 1.0) + smoke_cell52;
    highp float smoke_add57 = smoke_perm0(smoke_add56) + smoke_cell54;
    highp float smoke_sub58 = smoke_sub49 - 1.0;
    highp float smoke_add59 = smoke_perm0(smoke_add53 + 1.0) + smoke_cell54;
    highp float smoke_sub60 = smoke_sub47 - 1.0;
    highp float smoke_add61 = smoke_perm0(smoke_add56 + 1.0) + smoke_cell54;
    highp float smoke_sub62 = smoke_sub46 - 1.0;
    highp float smoke_lerp63 = smoke_lerp2(smoke_fade48, smoke_lerp2(smoke_fade50, smoke_grad4(smoke_perm0(smoke_add55 + 1.0), smoke_sub49, smoke_sub47, smoke_sub62), smoke_grad4(smoke_perm0(smoke_add57 + 1.0), smoke_sub58, smoke_sub47, smoke_sub62)), smoke_lerp2(smoke_fade50, smoke_grad4(smoke_perm0(smoke_add59 + 1.0), smoke_sub49, smoke_sub60, smoke_sub62), smoke_grad4(smoke_perm0(smoke_add61 + 1.0), smoke_sub58, smoke_sub60, smoke_sub62)));
    return 0.96 * smoke_lerp2(smoke_fade1(smoke_sub46), smoke_lerp2(smoke_fade48, smoke_lerp2(smoke_fade50, smoke_grad4(smoke_perm0(smoke_add55), smoke_sub49, smoke_sub47, smoke_sub46), smoke_grad4(smoke_perm0(smoke_add57), smoke_sub58, smoke_sub47, smoke_sub46)), smoke_lerp2(smoke_fade50, smoke_grad4(smoke_perm0(smoke_add59), smoke_sub49, smoke_sub60, smoke_sub46), smoke_grad4(smoke_perm0(smoke_add61), smoke_sub58, smoke_sub60, smoke_sub46))), smoke_lerp63);
}

/* sin(x): x less k pi/2 in three parts (k the nearest integer to x 2/pi), then the sine or cosine polynomial by k mod 4 */
highp float smoke_sin6(highp float smoke_x65)
{
    highp float smoke_floor66 = floor(smoke_x65 * 0.6366197466850281 + 0.5);
    highp float smoke_sub67 = smoke_floor66 - 4.0 * floor(smoke_floor66 * 0.25);
    highp float smoke_sub68 = smoke_x65 - smoke_floor66 * 1.5703125 - smoke_floor66 * 0.0004837512969970703 - smoke_floor66 * 7.549790126404332e-08;
    highp float smoke_mul69 = smoke_sub68 * smoke_sub68;
    highp float smoke_add70 = smoke_sub68 + smoke_sub68 * smoke_mul69 * (smoke_mul69 * (smoke_mul69 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    highp float smoke_add71 = 1.0 - smoke_mul69 * 0.5 + smoke_mul69 * smoke_mul69 * (smoke_mul69 * (smoke_mul69 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return smoke_sub67 < 0.5 ? smoke_add70 : (smoke_sub67 < 1.5 ? smoke_add71 : (smoke_sub67 < 2.5 ? -smoke_add70 : -smoke_add71));
}

/* cos(x) as sin(x) one quadrant on */
highp float smoke_cos7(highp float smoke_x73)
{
    highp float smoke_floor74 = floor(smoke_x73 * 0.6366197466850281 + 0.5);
    highp float smoke_add75 = smoke_floor74 + 1.0;
    highp float smoke_sub76 = smoke_add75 - 4.0 * floor(smoke_add75 * 0.25);
    highp float smoke_sub77 = smoke_x73 - smoke_floor74 * 1.5703125 - smoke_floor74 * 0.0004837512969970703 - smoke_floor74 * 7.549790126404332e-08;
    highp float smoke_mul78 = smoke_sub77 * smoke_sub77;
    highp float smoke_add79 = smoke_sub77 + smoke_sub77 * smoke_mul78 * (smoke_mul78 * (smoke_mul78 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    highp float smoke_add80 = 1.0 - smoke_mul78 * 0.5 + smoke_mul78 * smoke_mul78 * (smoke_mul78 * (smoke_mul78 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return smoke_sub76 < 0.5 ? smoke_add79 : (smoke_sub76 < 1.5 ? smoke_add80 : (smoke_sub76 < 2.5 ? -smoke_add79 : -smoke_add80));
}

highp vec3 smoke_color(highp vec3 smoke_P, highp float ntime)
{
    highp float smoke_mul82 = 6.283185307179586 * ntime;
    highp vec3 smoke_vadd83 = smoke_P + ((vec3(1.0, 0.0, 0.0) * smoke_cos7(smoke_mul82) + vec3(0.0, 0.0, 1.0) * smoke_sin6(smoke_mul82) - vec3(1.0, 0.0, 0.0)) * 0.15 + vec3(0.0, (-1.0), 0.0) * (1.2 * ntime));
    highp vec3 smoke_vscale84 = smoke_vadd83 * 2.0;
    highp vec3 smoke_vscale85 = smoke_vscale84 * 2.0;
    highp vec3 smoke_vscale86 = smoke_vscale84 * 4.0;
    highp float smoke_add87 = abs(smoke_snoise5(smoke_vscale84.x, smoke_vscale84.y, smoke_vscale84.z, 0.0)) + 0.5 * abs(smoke_snoise5(smoke_vscale85.x, smoke_vscale85.y, smoke_vscale85.z, 1.0)) + 0.25 * abs(smoke_snoise5(smoke_vscale86.x, smoke_vscale86.y, smoke_vscale86.z, 2.0));
    highp vec3 smoke_vadd88 = (smoke_vadd83 + vec3(smoke_add87, smoke_add87, smoke_add87) * 0.12) * 2.5 + vec3(0.1, 0.2, 0.37);
    highp vec3 smoke_vscale89 = smoke_vadd88 * 2.0;
    highp vec3 smoke_vscale90 = smoke_vadd88 * 4.0;
    highp float smoke_add91 = abs(smoke_snoise5(smoke_vadd88.x, smoke_vadd88.y, smoke_vadd88.z, 0.0)) + 0.5 * abs(smoke_snoise5(smoke_vscale89.x, smoke_vscale89.y, smoke_vscale89.z, 1.0)) + 0.25 * abs(smoke_snoise5(smoke_vscale90.x, smoke_vscale90.y, smoke_vscale90.z, 2.0));
    highp vec3 smoke_vscale92 = smoke_vadd88 * 8.0;
    highp vec3 smoke_vscale93 = smoke_vadd88 * 16.0;
    highp float smoke_mul94 = 0.9 * (smoke_add91 + 0.125 * abs(smoke_snoise5(smoke_vscale92.x, smoke_vscale92.y, smoke_vscale92.z, 3.0)) + 0.0625 * abs(smoke_snoise5(smoke_vscale93.x, smoke_vscale93.y, smoke_vscale93.z, 4.0)));
    highp float smoke_mul95 = 3.0 * min(max(smoke_mul94 < 0.15 ? 0.0 : (smoke_mul94 >= 1.1 ? 1.0 : (smoke_mul94 - 0.15) / (1.1 - 0.15) * ((smoke_mul94 - 0.15) / (1.1 - 0.15)) * (3.0 - 2.0 * ((smoke_mul94 - 0.15) / (1.1 - 0.15)))), 0.0), 1.0);
    highp float smoke_min96 = min(floor(smoke_mul95), 2.0);
    highp vec3 smoke_vsellt97 = smoke_min96 < 1.0 ? vec3(0.02, 0.02, 0.03) : (smoke_min96 < 2.0 ? vec3(0.02, 0.02, 0.03) : vec3(0.25, 0.25, 0.28));
    highp vec3 smoke_vscale98 = smoke_vsellt97 * (-0.5);
    highp vec3 smoke_vsellt99 = smoke_min96 < 1.0 ? vec3(0.02, 0.02, 0.03) : (smoke_min96 < 2.0 ? vec3(0.25, 0.25, 0.28) : vec3(0.6, 0.6, 0.62));
    highp vec3 smoke_vsellt100 = smoke_min96 < 1.0 ? vec3(0.25, 0.25, 0.28) : (smoke_min96 < 2.0 ? vec3(0.6, 0.6, 0.62) : vec3(0.92, 0.92, 0.95));
    highp vec3 smoke_vsellt101 = smoke_min96 < 1.0 ? vec3(0.6, 0.6, 0.62) : vec3(0.92, 0.92, 0.95);
    highp float smoke_sub102 = smoke_mul95 - smoke_min96;
    highp vec3 smoke_vscale103 = ((smoke_vscale98 + smoke_vsellt99 * 1.5 + smoke_vsellt100 * (-1.5) + smoke_vsellt101 * 0.5) * smoke_sub102 + (smoke_vsellt97 + smoke_vsellt99 * (-2.5) + smoke_vsellt100 * 2.0 + smoke_vsellt101 * (-0.5))) * smoke_sub102;
    highp vec3 smoke_rgb9 = (smoke_vscale103 + (smoke_vscale98 + smoke_vsellt100 * 0.5)) * smoke_sub102 + smoke_vsellt99;
    return smoke_rgb9;
}

highp float smoke_srgb15(highp float v)
{
    v = min(max(v, 0.0), 1.0);
    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    highp float smoke_frame11 = floor(iTime * 24.0);
    highp float ntime = min(max(smoke_frame11, 0.0), 3.0) / 3.0;
    highp float smoke_scale12 = min(iResolution.x / 64.0, iResolution.y / 64.0);
    highp vec2 smoke_px13 = (fragCoord - 0.5 * (iResolution.xy - smoke_scale12 * vec2(64.0, 64.0))) / smoke_scale12;
    bool smoke_inside14 = smoke_px13.x >= 0.0 && smoke_px13.y >= 0.0 && smoke_px13.x <= 64.0 && smoke_px13.y <= 64.0;
    /* The reference camera: orthographic, down -z onto the plane z = 0;
     * the texture point is the pixel centre on the view window. */
    highp vec3 smoke_w107 = vec3((-1.0) + smoke_px13.x * 0.03125, (-1.0) + smoke_px13.y * 0.03125, 0.0);
    highp vec3 smoke_P105 = vec3(smoke_w107.x, smoke_w107.y, 0.0);
    highp vec3 smoke_c106 = smoke_color(smoke_P105, ntime);
    highp vec3 smoke_out10;
    smoke_out10 = smoke_c106;
    if (!smoke_inside14)
        smoke_out10 = vec3(0.0);
    fragColor = vec4(smoke_srgb15(smoke_out10.x), smoke_srgb15(smoke_out10.y), smoke_srgb15(smoke_out10.z), 1.0);
}
