/* texanim Shadertoy form flame (exact mode: the reference noise): generated, do not edit.
 * Paste into Shadertoy's Image tab as it is. The scene's 64 x 64 view is
 * fitted to iResolution; frame i of 4 shows from iTime = i / 24 s, the last
 * one held after the end.
 * Colour is sRGB-encoded, as the 8-bit PNGs of texanim render. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float flame_perm0(highp float flame_v16)
{
    highp float flame_imod17 = flame_v16 - 289.0 * floor((flame_v16 + 0.5) / 289.0);
    highp float flame_mul18 = (34.0 * flame_imod17 + 10.0) * flame_imod17;
    return flame_mul18 - 289.0 * floor((flame_mul18 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float flame_fade1(highp float flame_t20)
{
    return flame_t20 * flame_t20 * flame_t20 * (flame_t20 * (flame_t20 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float flame_lerp2(highp float flame_t22, highp float flame_a23, highp float flame_b24)
{
    return flame_a23 + flame_t22 * (flame_b24 - flame_a23);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float flame_cell3(highp float flame_v26, highp float flame_sm27)
{
    highp float flame_add28 = floor(flame_v26) + flame_sm27;
    highp float flame_sub29 = flame_add28 - 289.0 * floor(flame_add28 * 0.0034602076124567475);
    highp float flame_sellt30 = flame_sub29 < 0.0 ? flame_sub29 + 289.0 : flame_sub29;
    return flame_sellt30 < 288.5 ? flame_sellt30 : flame_sellt30 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
highp float flame_grad4(highp float flame_h32, highp float flame_x33, highp float flame_y34, highp float flame_z35)
{
    highp float flame_imod36 = flame_h32 - 16.0 * floor((flame_h32 + 0.5) / 16.0);
    highp float flame_imod37 = flame_imod36 - 2.0 * floor((flame_imod36 + 0.5) / 2.0);
    highp float flame_sellt38 = flame_imod36 < 7.5 ? flame_x33 : flame_y34;
    highp float flame_floor39 = floor(flame_imod36 * 0.5);
    highp float flame_sellt40 = flame_imod36 < 3.5 ? flame_y34 : (flame_imod36 < 11.5 ? flame_z35 : (flame_imod37 < 0.5 ? flame_x33 : flame_z35));
    return (flame_imod37 < 0.5 ? flame_sellt38 : -flame_sellt38) + (flame_floor39 - 2.0 * floor((flame_floor39 + 0.5) / 2.0) < 0.5 ? flame_sellt40 : -flame_sellt40);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
highp float flame_snoise5(highp float flame_x42, highp float flame_y43, highp float flame_z44, highp float flame_sm45)
{
    highp float flame_sub46 = flame_z44 - floor(flame_z44);
    highp float flame_sub47 = flame_y43 - floor(flame_y43);
    highp float flame_fade48 = flame_fade1(flame_sub47);
    highp float flame_sub49 = flame_x42 - floor(flame_x42);
    highp float flame_fade50 = flame_fade1(flame_sub49);
    highp float flame_cell51 = flame_cell3(flame_x42, flame_sm45);
    highp float flame_cell52 = flame_cell3(flame_y43, flame_sm45);
    highp float flame_add53 = flame_perm0(flame_cell51) + flame_cell52;
    highp float flame_cell54 = flame_cell3(flame_z44, flame_sm45);
    highp float flame_add55 = flame_perm0(flame_add53) + flame_cell54;
    highp float flame_add56 = flame_perm0(flame_cell51 + 1.0) + flame_cell52;
    highp float flame_add57 = flame_perm0(flame_add56) + flame_cell54;
    highp float flame_sub58 = flame_sub49 - 1.0;
    highp float flame_add59 = flame_perm0(flame_add53 + 1.0) + flame_cell54;
    highp float flame_sub60 = flame_sub47 - 1.0;
    highp float flame_add61 = flame_perm0(flame_add56 + 1.0) + flame_cell54;
    highp float flame_sub62 = flame_sub46 - 1.0;
    highp float flame_lerp63 = flame_lerp2(flame_fade48, flame_lerp2(flame_fade50, flame_grad4(flame_perm0(flame_add55 + 1.0), flame_sub49, flame_sub47, flame_sub62), flame_grad4(flame_perm0(flame_add57 + 1.0), flame_sub58, flame_sub47, flame_sub62)), flame_lerp2(flame_fade50, flame_grad4(flame_perm0(flame_add59 + 1.0), flame_sub49, flame_sub60, flame_sub62), flame_grad4(flame_perm0(flame_add61 + 1.0), flame_sub58, flame_sub60, flame_sub62)));
    return 0.96 * flame_lerp2(flame_fade1(flame_sub46), flame_lerp2(flame_fade48, flame_lerp2(flame_fade50, flame_grad4(flame_perm0(flame_add55), flame_sub49, flame_sub47, flame_sub46), flame_grad4(flame_perm0(flame_add57), flame_sub58, flame_sub47, flame_sub46)), flame_lerp2(flame_fade50, flame_grad4(flame_perm0(flame_add59), flame_sub49, flame_sub60, flame_sub46), flame_grad4(flame_perm0(flame_add61), flame_sub58, flame_sub60, flame_sub46))), flame_lerp63);
}

/* sin(x): x less k pi/2 in three parts (k the nearest integer to x 2/pi), then the sine or cosine polynomial by k mod 4 */
highp float flame_sin6(highp float flame_x65)
{
    highp float flame_floor66 = floor(flame_x65 * 0.6366197466850281 + 0.5);
    highp float flame_sub67 = flame_floor66 - 4.0 * floor(flame_floor66 * 0.25);
    highp float flame_sub68 = flame_x65 - flame_floor66 * 1.5703125 - flame_floor66 * 0.0004837512969970703 - flame_floor66 * 7.549790126404332e-08;
    highp float flame_mul69 = flame_sub68 * flame_sub68;
    highp float flame_add70 = flame_sub68 + flame_sub68 * flame_mul69 * (flame_mul69 * (flame_mul69 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    highp float flame_add71 = 1.0 - flame_mul69 * 0.5 + flame_mul69 * flame_mul69 * (flame_mul69 * (flame_mul69 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return flame_sub67 < 0.5 ? flame_add70 : (flame_sub67 < 1.5 ? flame_add71 : (flame_sub67 < 2.5 ? -flame_add70 : -flame_add71));
}

/* cos(x) as sin(x) one quadrant on */
highp float flame_cos7(highp float flame_x73)
{
    highp float flame_floor74 = floor(flame_x73 * 0.6366197466850281 + 0.5);
    highp float flame_add75 = flame_floor74 + 1.0;
    highp float flame_sub76 = flame_add75 - 4.0 * floor(flame_add75 * 0.25);
    highp float flame_sub77 = flame_x73 - flame_floor74 * 1.5703125 - flame_floor74 * 0.0004837512969970703 - flame_floor74 * 7.549790126404332e-08;
    highp float flame_mul78 = flame_sub77 * flame_sub77;
    highp float flame_add79 = flame_sub77 + flame_sub77 * flame_mul78 * (flame_mul78 * (flame_mul78 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    highp float flame_add80 = 1.0 - flame_mul78 * 0.5 + flame_mul78 * flame_mul78 * (flame_mul78 * (flame_mul78 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return flame_sub76 < 0.5 ? flame_add79 : (flame_sub76 < 1.5 ? flame_add80 : (flame_sub76 < 2.5 ? -flame_add79 : -flame_add80));
}

highp vec3 flame_color(highp vec3 flame_P, highp float ntime)
{
    highp float flame_div82 = flame_P.x / 0.55;
    highp float flame_mul83 = 18.84955592153876 * ntime;
    highp vec3 flame_vadd84 = vec3(1.0, 0.0, 0.0) * (0.05 * (1.0 - 0.2 * flame_cos7(flame_mul83))) + vec3(0.0, 0.0, 1.0) * (0.05 * (0.0 - 0.2 * flame_sin6(flame_mul83))) + vec3(0.0, (-1.0), 0.0) * -(1.5 * ntime);
    highp vec3 flame_vsub85 = flame_P - flame_vadd84;
    highp vec3 flame_vscale86 = flame_vsub85 * 4.0;
    highp float flame_snoise87 = flame_snoise5(flame_vscale86.x, flame_vscale86.y, flame_vscale86.z, 0.0);
    highp vec3 flame_vmul88 = (flame_vsub85 + vec3(flame_snoise87, flame_snoise87, flame_snoise87) * 0.05) * 3.0 * vec3(1.0, 0.5, 1.0);
    highp vec3 flame_vscale89 = flame_vmul88 * 2.0;
    highp vec3 flame_vscale90 = flame_vmul88 * 4.0;
    highp float flame_add91 = abs(flame_snoise5(flame_vmul88.x, flame_vmul88.y, flame_vmul88.z, 0.0)) + 0.5 * abs(flame_snoise5(flame_vscale89.x, flame_vscale89.y, flame_vscale89.z, 1.0)) + 0.25 * abs(flame_snoise5(flame_vscale90.x, flame_vscale90.y, flame_vscale90.z, 2.0));
    highp vec3 flame_vscale92 = flame_vmul88 * 8.0;
    highp vec3 flame_vscale93 = flame_vmul88 * 16.0;
    highp float flame_mul94 = 0.9 * (flame_add91 + 0.125 * abs(flame_snoise5(flame_vscale92.x, flame_vscale92.y, flame_vscale92.z, 3.0)) + 0.0625 * abs(flame_snoise5(flame_vscale93.x, flame_vscale93.y, flame_vscale93.z, 4.0)));
    highp float flame_mul95 = 5.0 * min(max(min(max(1.0 - (flame_P.y - (-1.0)) / 1.9 - flame_div82 * flame_div82 - flame_mul94, 0.0), 1.0), 0.0), 1.0);
    highp float flame_min96 = min(floor(flame_mul95), 4.0);
    highp vec3 flame_vsellt97 = flame_min96 < 2.0 ? vec3(0.0, 0.0, 0.0) : (flame_min96 < 3.0 ? vec3(0.35, 0.02, 0.0) : (flame_min96 < 4.0 ? vec3(0.85, 0.18, 0.01) : vec3(1.0, 0.55, 0.08)));
    highp vec3 flame_vscale98 = flame_vsellt97 * (-0.5);
    highp vec3 flame_vsellt99 = flame_min96 < 2.0 ? (flame_min96 < 1.0 ? vec3(0.0, 0.0, 0.0) : vec3(0.35, 0.02, 0.0)) : (flame_min96 < 3.0 ? vec3(0.85, 0.18, 0.01) : (flame_min96 < 4.0 ? vec3(1.0, 0.55, 0.08) : vec3(1.0, 0.9, 0.45)));
    highp vec3 flame_vsellt100 = flame_min96 < 2.0 ? (flame_min96 < 1.0 ? vec3(0.35, 0.02, 0.0) : vec3(0.85, 0.18, 0.01)) : (flame_min96 < 3.0 ? vec3(1.0, 0.55, 0.08) : (flame_min96 < 4.0 ? vec3(1.0, 0.9, 0.45) : vec3(1.0, 1.0, 0.9)));
    highp vec3 flame_vsellt101 = flame_min96 < 2.0 ? (flame_min96 < 1.0 ? vec3(0.85, 0.18, 0.01) : vec3(1.0, 0.55, 0.08)) : (flame_min96 < 3.0 ? vec3(1.0, 0.9, 0.45) : vec3(1.0, 1.0, 0.9));
    highp float flame_sub102 = flame_mul95 - flame_min96;
    highp vec3 flame_vscale103 = ((flame_vscale98 + flame_vsellt99 * 1.5 + flame_vsellt100 * (-1.5) + flame_vsellt101 * 0.5) * flame_sub102 + (flame_vsellt97 + flame_vsellt99 * (-2.5) + flame_vsellt100 * 2.0 + flame_vsellt101 * (-0.5))) * flame_sub102;
    highp vec3 flame_rgb9 = (flame_vscale103 + (flame_vscale98 + flame_vsellt100 * 0.5)) * flame_sub102 + flame_vsellt99;
    return flame_rgb9;
}

highp float flame_srgb15(highp float v)
{
    v = min(max(v, 0.0), 1.0);
    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    highp float flame_frame11 = floor(iTime * 24.0);
    highp float ntime = min(max(flame_frame11, 0.0), 3.0) / 3.0;
    highp float flame_scale12 = min(iResolution.x / 64.0, iResolution.y / 64.0);
    highp vec2 flame_px13 = (fragCoord - 0.5 * (iResolution.xy - flame_scale12 * vec2(64.0, 64.0))) / flame_scale12;
    bool flame_inside14 = flame_px13.x >= 0.0 && flame_px13.y >= 0.0 && flame_px13.x <= 64.0 && flame_px13.y <= 64.0;
    /* The reference camera: orthographic, down -z onto the plane z = 0;
     * the texture point is the pixel centre on the view window. */
    highp vec3 flame_w107 = vec3((-1.0) + flame_px13.x * 0.03125, (-1.0) + flame_px13.y * 0.03125, 0.0);
    highp vec3 flame_P105 = vec3(flame_w107.x, flame_w107.y, 0.0);
    highp vec3 flame_c106 = flame_color(flame_P105, ntime);
    highp vec3 flame_out10;
    flame_out10 = flame_c106;
    if (!flame_inside14)
        flame_out10 = vec3(0.0);
    fragColor = vec4(flame_srgb15(flame_out10.x), flame_srgb15(flame_out10.y), flame_srgb15(flame_out10.z), 1.0);
}
