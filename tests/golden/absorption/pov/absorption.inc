// texanim: texture functions for POV-Ray 3.7 (exact noise)
//   ta_value(x,y,z): the texture value; ta_r/_g/_b(x,y,z): its colour
//   ta_pigment: that colour as a pigment; ta_normal: the value as bumps
#ifndef (ntime) #declare ntime = 0; #end
// exact signed 3-D noise (lib/noise_tmpl.h): function(x, y, z, 289 + seed)
#declare ta_n71 = function(ta_a0, ta_a1, ta_a2) {
  (0.96*(ta_a1+(ta_a0*(ta_a2-ta_a1))))
}
#declare ta_n70 = function(ta_a0, ta_a1, ta_a2, ta_a3, ta_a4, ta_a5) {
  ta_n71(ta_a1,(ta_a2+(ta_a0*(ta_a3-ta_a2))),(ta_a4+(ta_a0*(ta_a5-ta_a4))))
}
#declare ta_n69 = function(ta_a0, ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7, ta_a8, ta_a9, ta_a10) {
  ta_n70(ta_a1,ta_a2,(ta_a3+(ta_a0*(ta_a4-ta_a3))),(ta_a5+(ta_a0*(ta_a6-ta_a5))),(ta_a7+(ta_a0*(ta_a8-ta_a7))),(ta_a9+(ta_a0*(ta_a10-ta_a9))))
}
#declare ta_n68 = function(ta_a0, ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7, ta_a8, ta_a9, ta_a10) {
  ta_n69((((ta_a0*ta_a0)*ta_a0)*((ta_a0*((ta_a0*6)-15))+10)),(((ta_a1*ta_a1)*ta_a1)*((ta_a1*((ta_a1*6)-15))+10)),(((ta_a2*ta_a2)*ta_a2)*((ta_a2*((ta_a2*6)-15))+10)),
  select((ta_a3-7),select((ta_a3-3),select((ta_a3-1),(ta_a0+ta_a1),((-ta_a0)+ta_a1),(ta_a0-ta_a1)),((-ta_a0)-ta_a1),select((ta_a3-5),(ta_a0+ta_a2),((-ta_a0)+ta_a2),(ta_a0-ta_a2))),((-ta_a0)-ta_a2),select((ta_a3-11),select((ta_a3-9),(ta_a1+ta_a2),((-ta_a1)+ta_a2),(ta_a1-ta_a2)),((-ta_a1)-ta_a2),select((ta_a3-13),(ta_a0+ta_a1),((-ta_a1)+ta_a2),select((ta_a3-15),((-ta_a0)+ta_a1),((-ta_a1)-ta_a2))))),
  select((ta_a4-7),select((ta_a4-3),select((ta_a4-1),((ta_a0-1)+ta_a1),((-(ta_a0-1))+ta_a1),((ta_a0-1)-ta_a1)),((-(ta_a0-1))-ta_a1),select((ta_a4-5),((ta_a0-1)+ta_a2),((-(ta_a0-1))+ta_a2),((ta_a0-1)-ta_a2))),((-(ta_a0-1))-ta_a2),select((ta_a4-11),select((ta_a4-9),(ta_a1+ta_a2),((-ta_a1)+ta_a2),(ta_a1-ta_a2)),((-ta_a1)-ta_a2),select((ta_a4-13),((ta_a0-1)+ta_a1),((-ta_a1)+ta_a2),select((ta_a4-15),((-(ta_a0-1))+ta_a1),((-ta_a1)-ta_a2))))),
  select((ta_a5-7),select((ta_a5-3),select((ta_a5-1),(ta_a0+(ta_a1-1)),((-ta_a0)+(ta_a1-1)),(ta_a0-(ta_a1-1))),((-ta_a0)-(ta_a1-1)),select((ta_a5-5),(ta_a0+ta_a2),((-ta_a0)+ta_a2),(ta_a0-ta_a2))),((-ta_a0)-ta_a2),select((ta_a5-11),select((ta_a5-9),((ta_a1-1)+ta_a2),((-(ta_a1-1))+ta_a2),((ta_a1-1)-ta_a2)),((-(ta_a1-1))-ta_a2),select((ta_a5-13),(ta_a0+(ta_a1-1)),((-(ta_a1-1))+ta_a2),select((ta_a5-15),((-ta_a0)+(ta_a1-1)),((-(ta_a1-1))-ta_a2))))),
  select((ta_a6-7),select((ta_a6-3),select((ta_a6-1),((ta_a0-1)+(ta_a1-1)),((-(ta_a0-1))+(ta_a1-1)),((ta_a0-1)-(ta_a1-1))),((-(ta_a0-1))-(ta_a1-1)),select((ta_a6-5),((ta_a0-1)+ta_a2),((-(ta_a0-1))+ta_a2),((ta_a0-1)-ta_a2))),((-(ta_a0-1))-ta_a2),select((ta_a6-11),select((ta_a6-9),((ta_a1-1)+ta_a2),((-(ta_a1-1))+ta_a2),((ta_a1-1)-ta_a2)),((-(ta_a1-1))-ta_a2),select((ta_a6-13),((ta_a0-1)+(ta_a1-1)),((-(ta_a1-1))+ta_a2),select((ta_a6-15),((-(ta_a0-1))+(ta_a1-1)),((-(ta_a1-1))-ta_a2))))),
  select((ta_a7-7),select((ta_a7-3),select((ta_a7-1),(ta_a0+ta_a1),((-ta_a0)+ta_a1),(ta_a0-ta_a1)),((-ta_a0)-ta_a1),select((ta_a7-5),(ta_a0+(ta_a2-1)),((-ta_a0)+(ta_a2-1)),(ta_a0-(ta_a2-1)))),((-ta_a0)-(ta_a2-1)),select((ta_a7-11),select((ta_a7-9),(ta_a1+(ta_a2-1)),((-ta_a1)+(ta_a2-1)),(ta_a1-(ta_a2-1))),((-ta_a1)-(ta_a2-1)),select((ta_a7-13),(ta_a0+ta_a1),((-ta_a1)+(ta_a2-1)),select((ta_a7-15),((-ta_a0)+ta_a1),((-ta_a1)-(ta_a2-1)))))),
  select((ta_a8-7),select((ta_a8-3),select((ta_a8-1),((ta_a0-1)+ta_a1),((-(ta_a0-1))+ta_a1),((ta_a0-1)-ta_a1)),((-(ta_a0-1))-ta_a1),select((ta_a8-5),((ta_a0-1)+(ta_a2-1)),((-(ta_a0-1))+(ta_a2-1)),((ta_a0-1)-(ta_a2-1)))),((-(ta_a0-1))-(ta_a2-1)),select((ta_a8-11),select((ta_a8-9),(ta_a1+(ta_a2-1)),((-ta_a1)+(ta_a2-1)),(ta_a1-(ta_a2-1))),((-ta_a1)-(ta_a2-1)),select((ta_a8-13),((ta_a0-1)+ta_a1),((-ta_a1)+(ta_a2-1)),select((ta_a8-15),((-(ta_a0-1))+ta_a1),((-ta_a1)-(ta_a2-1)))))),
  select((ta_a9-7),select((ta_a9-3),select((ta_a9-1),(ta_a0+(ta_a1-1)),((-ta_a0)+(ta_a1-1)),(ta_a0-(ta_a1-1))),((-ta_a0)-(ta_a1-1)),select((ta_a9-5),(ta_a0+(ta_a2-1)),((-ta_a0)+(ta_a2-1)),(ta_a0-(ta_a2-1)))),((-ta_a0)-(ta_a2-1)),select((ta_a9-11),select((ta_a9-9),((ta_a1-1)+(ta_a2-1)),((-(ta_a1-1))+(ta_a2-1)),((ta_a1-1)-(ta_a2-1))),((-(ta_a1-1))-(ta_a2-1)),select((ta_a9-13),(ta_a0+(ta_a1-1)),((-(ta_a1-1))+(ta_a2-1)),select((ta_a9-15),((-ta_a0)+(ta_a1-1)),((-(ta_a1-1))-(ta_a2-1)))))),
  select((ta_a10-7),select((ta_a10-3),select((ta_a10-1),((ta_a0-1)+(ta_a1-1)),((-(ta_a0-1))+(ta_a1-1)),((ta_a0-1)-(ta_a1-1))),((-(ta_a0-1))-(ta_a1-1)),select((ta_a10-5),((ta_a0-1)+(ta_a2-1)),((-(ta_a0-1))+(ta_a2-1)),((ta_a0-1)-(ta_a2-1)))),((-(ta_a0-1))-(ta_a2-1)),select((ta_a10-11),select((ta_a10-9),((ta_a1-1)+(ta_a2-1)),((-(ta_a1-1))+(ta_a2-1)),((ta_a1-1)-(ta_a2-1))),((-(ta_a1-1))-(ta_a2-1)),select((ta_a10-13),((ta_a0-1)+(ta_a1-1)),((-(ta_a1-1))+(ta_a2-1)),select((ta_a10-15),((-(ta_a0-1))+(ta_a1-1)),((-(ta_a1-1))-(ta_a2-1)))))))
}
#declare ta_n67 = function(ta_a0, ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6) {
  ta_n68(ta_a0,ta_a1,ta_a2,mod(mod((((34*ta_a3)+10)*ta_a3),289),16),mod(mod((((34*ta_a5)+10)*ta_a5),289),16),mod(mod((((34*ta_a4)+10)*ta_a4),289),16),mod(mod((((34*ta_a6)+10)*ta_a6),289),16),mod(mod((((34*ta_a3)+44)*(ta_a3+1)),289),16),mod(mod((((34*ta_a5)+44)*(ta_a5+1)),289),16),mod(mod((((34*ta_a4)+44)*(ta_a4+1)),289),16),mod(mod((((34*ta_a6)+44)*(ta_a6+1)),289),16))
}
#declare ta_n66 = function(ta_a0, ta_a1, ta_a2, ta_a3, ta_a4, ta_a5) {
  ta_n67(ta_a0,ta_a1,ta_a2,(mod((((34*ta_a4)+10)*ta_a4),289)+ta_a3),(mod((((34*ta_a4)+44)*(ta_a4+1)),289)+ta_a3),(mod((((34*ta_a5)+10)*ta_a5),289)+ta_a3),(mod((((34*ta_a5)+44)*(ta_a5+1)),289)+ta_a3))
}
#declare ta_n65 = function(ta_a0, ta_a1, ta_a2, ta_a3, ta_a4, ta_a5) {
  ta_n66(ta_a0,ta_a1,ta_a2,ta_a5,(mod((((34*ta_a3)+10)*ta_a3),289)+ta_a4),(mod((((34*ta_a3)+44)*(ta_a3+1)),289)+ta_a4))
}
#declare ta_sn64 = function(ta_a0, ta_a1, ta_a2, ta_a3) {
  ta_n65((ta_a0-floor(ta_a0)),(ta_a1-floor(ta_a1)),(ta_a2-floor(ta_a2)),mod((floor(mod(ta_a0,289))+ta_a3),289),mod((floor(mod(ta_a1,289))+ta_a3),289),mod((floor(mod(ta_a2,289))+ta_a3),289))
}
// fbm, seed 0
#declare ta_fb72 = function(ta_a0, ta_a1, ta_a2) {
  ((((((ta_sn64(ta_a0,ta_a1,ta_a2,289))
  +(0.5*ta_sn64((ta_a0*2),(ta_a1*2),(ta_a2*2),290)))
  +(0.25*ta_sn64((ta_a0*4),(ta_a1*4),(ta_a2*4),291)))
  +(0.125*ta_sn64((ta_a0*8),(ta_a1*8),(ta_a2*8),292)))
  +(0.0625*ta_sn64((ta_a0*16),(ta_a1*16),(ta_a2*16),293)))
  +(0.03125*ta_sn64((ta_a0*32),(ta_a1*32),(ta_a2*32),294)))
}
#declare ta_u73 = max(ntime,0);
#declare ta_u74 = min(ta_u73,1);
#declare ta_u75 = pow(ta_u74,4);
#declare ta_u76 = (0.02*ta_u75);
#declare ta_u77 = (1-ta_u75);
#declare ta_u78 = (0.1*ta_u77);
#declare ta_u79 = (ta_u78+ta_u76);
#declare ta_u80 = (0*ta_u77);
#declare ta_u81 = (ta_u80+ta_u76);
#declare ta_u82 = (0.05*ta_u75);
#declare ta_u83 = (0.3*ta_u77);
#declare ta_u84 = (ta_u83+ta_u82);
#declare ta_u85 = pow(ta_u74,3.5);
#declare ta_u86 = (0.03*ta_u85);
#declare ta_u87 = (1-ta_u85);
#declare ta_u88 = (0.2*ta_u87);
#declare ta_u89 = (ta_u88+ta_u86);
#declare ta_u90 = (0.1*ta_u87);
#declare ta_u91 = (ta_u90+ta_u86);
#declare ta_u92 = (0.06*ta_u85);
#declare ta_u93 = (0.6*ta_u87);
#declare ta_u94 = (ta_u93+ta_u92);
#declare ta_u95 = pow(ta_u74,3);
#declare ta_u96 = (0.04*ta_u95);
#declare ta_u97 = (1-ta_u95);
#declare ta_u98 = (0.1*ta_u97);
#declare ta_u99 = (ta_u98+ta_u96);
#declare ta_u100 = (0.3*ta_u97);
#declare ta_u101 = (ta_u100+ta_u96);
#declare ta_u102 = (0.07*ta_u95);
#declare ta_u103 = (0.8*ta_u97);
#declare ta_u104 = (ta_u103+ta_u102);
#declare ta_u105 = pow(ta_u74,2.5);
#declare ta_u106 = (0.05*ta_u105);
#declare ta_u107 = (1-ta_u105);
#declare ta_u108 = (0*ta_u107);
#declare ta_u109 = (ta_u108+ta_u106);
#declare ta_u110 = (0.6*ta_u107);
#declare ta_u111 = (ta_u110+ta_u106);
#declare ta_u112 = (0.08*ta_u105);
#declare ta_u113 = (0.7*ta_u107);
#declare ta_u114 = (ta_u113+ta_u112);
#declare ta_u115 = pow(ta_u74,2);
#declare ta_u116 = (0.06*ta_u115);
#declare ta_u117 = (1-ta_u115);
#declare ta_u118 = (0.1*ta_u117);
#declare ta_u119 = (ta_u118+ta_u116);
#declare ta_u120 = (0.7*ta_u117);
#declare ta_u121 = (ta_u120+ta_u116);
#declare ta_u122 = (0.09*ta_u115);
#declare ta_u123 = (0.3*ta_u117);
#declare ta_u124 = (ta_u123+ta_u122);
#declare ta_u125 = pow(ta_u74,1.6);
#declare ta_u126 = (0.07*ta_u125);
#declare ta_u127 = (1-ta_u125);
#declare ta_u128 = (0.6*ta_u127);
#declare ta_u129 = (ta_u128+ta_u126);
#declare ta_u130 = (0.8*ta_u127);
#declare ta_u131 = (ta_u130+ta_u126);
#declare ta_u132 = (0.1*ta_u125);
#declare ta_u133 = (0.1*ta_u127);
#declare ta_u134 = (ta_u133+ta_u132);
#declare ta_u135 = pow(ta_u74,1.3);
#declare ta_u136 = (0.08*ta_u135);
#declare ta_u137 = (1-ta_u135);
#declare ta_u138 = (0.9*ta_u137);
#declare ta_u139 = (ta_u138+ta_u136);
#declare ta_u140 = (0.8*ta_u137);
#declare ta_u141 = (ta_u140+ta_u136);
#declare ta_u142 = (0.11*ta_u135);
#declare ta_u143 = (0.1*ta_u137);
#declare ta_u144 = (ta_u143+ta_u142);
#declare ta_u145 = (0.09*ta_u74);
#declare ta_u146 = (1-ta_u74);
#declare ta_u147 = (ta_u146+ta_u145);
#declare ta_u148 = (0.5*ta_u146);
#declare ta_u149 = (ta_u148+ta_u145);
#declare ta_u150 = (0.12*ta_u74);
#declare ta_u151 = (0*ta_u146);
#declare ta_u152 = (ta_u151+ta_u150);
#declare ta_u153 = pow(ta_u74,0.7);
#declare ta_u154 = (0.1*ta_u153);
#declare ta_u155 = (1-ta_u153);
#declare ta_u156 = (0.9*ta_u155);
#declare ta_u157 = (ta_u156+ta_u154);
#declare ta_u158 = (0.2*ta_u155);
#declare ta_u159 = (ta_u158+ta_u154);
#declare ta_u160 = (0.13*ta_u153);
#declare ta_u161 = (0.1*ta_u155);
#declare ta_u162 = (ta_u161+ta_u160);
#declare ta_u163 = pow(ta_u74,0.5);
#declare ta_u164 = (0.11*ta_u163);
#declare ta_u165 = (1-ta_u163);
#declare ta_u166 = (0.7*ta_u165);
#declare ta_u167 = (ta_u166+ta_u164);
#declare ta_u168 = (0*ta_u165);
#declare ta_u169 = (ta_u168+ta_u164);
#declare ta_u170 = (0.14*ta_u163);
#declare ta_u171 = (0.2*ta_u165);
#declare ta_u172 = (ta_u171+ta_u170);
#declare ta_u173 = ((-0.5)*ta_u79);
#declare ta_u174 = (1.5*ta_u79);
#declare ta_u175 = (ta_u173+ta_u174);
#declare ta_u176 = ((-1.5)*ta_u89);
#declare ta_u177 = (ta_u175+ta_u176);
#declare ta_u178 = (0.5*ta_u99);
#declare ta_u179 = (ta_u177+ta_u178);
#declare ta_u180 = ((-2.5)*ta_u79);
#declare ta_u181 = (ta_u79+ta_u180);
#declare ta_u182 = (2*ta_u89);
#declare ta_u183 = (ta_u181+ta_u182);
#declare ta_u184 = ((-0.5)*ta_u99);
#declare ta_u185 = (ta_u183+ta_u184);
#declare ta_u186 = (0.5*ta_u89);
#declare ta_u187 = (ta_u173+ta_u186);
#declare ta_u188 = (1.5*ta_u89);
#declare ta_u189 = (ta_u173+ta_u188);
#declare ta_u190 = ((-1.5)*ta_u99);
#declare ta_u191 = (ta_u189+ta_u190);
#declare ta_u192 = (0.5*ta_u109);
#declare ta_u193 = (ta_u191+ta_u192);
#declare ta_u194 = ((-2.5)*ta_u89);
#declare ta_u195 = (ta_u79+ta_u194);
#declare ta_u196 = (2*ta_u99);
#declare ta_u197 = (ta_u195+ta_u196);
#declare ta_u198 = ((-0.5)*ta_u109);
#declare ta_u199 = (ta_u197+ta_u198);
#declare ta_u200 = (ta_u173+ta_u178);
#declare ta_u201 = ((-0.5)*ta_u89);
#declare ta_u202 = (1.5*ta_u99);
#declare ta_u203 = (ta_u201+ta_u202);
#declare ta_u204 = ((-1.5)*ta_u109);
#declare ta_u205 = (ta_u203+ta_u204);
#declare ta_u206 = (0.5*ta_u119);
#declare ta_u207 = (ta_u205+ta_u206);
#declare ta_u208 = ((-2.5)*ta_u99);
#declare ta_u209 = (ta_u89+ta_u208);
#declare ta_u210 = (2*ta_u109);
#declare ta_u211 = (ta_u209+ta_u210);
#declare ta_u212 = ((-0.5)*ta_u119);
#declare ta_u213 = (ta_u211+ta_u212);
#declare ta_u214 = (ta_u201+ta_u192);
#declare ta_u215 = (1.5*ta_u109);
#declare ta_u216 = (ta_u184+ta_u215);
#declare ta_u217 = ((-1.5)*ta_u119);
#declare ta_u218 = (ta_u216+ta_u217);
#declare ta_u219 = (0.5*ta_u129);
#declare ta_u220 = (ta_u218+ta_u219);
#declare ta_u221 = ((-2.5)*ta_u109);
#declare ta_u222 = (ta_u99+ta_u221);
#declare ta_u223 = (2*ta_u119);
#declare ta_u224 = (ta_u222+ta_u223);
#declare ta_u225 = ((-0.5)*ta_u129);
#declare ta_u226 = (ta_u224+ta_u225);
#declare ta_u227 = (ta_u184+ta_u206);
#declare ta_u228 = (1.5*ta_u119);
#declare ta_u229 = (ta_u198+ta_u228);
#declare ta_u230 = ((-1.5)*ta_u129);
#declare ta_u231 = (ta_u229+ta_u230);
#declare ta_u232 = (0.5*ta_u139);
#declare ta_u233 = (ta_u231+ta_u232);
#declare ta_u234 = ((-2.5)*ta_u119);
#declare ta_u235 = (ta_u109+ta_u234);
#declare ta_u236 = (2*ta_u129);
#declare ta_u237 = (ta_u235+ta_u236);
#declare ta_u238 = ((-0.5)*ta_u139);
#declare ta_u239 = (ta_u237+ta_u238);
#declare ta_u240 = (ta_u198+ta_u219);
#declare ta_u241 = (1.5*ta_u129);
#declare ta_u242 = (ta_u212+ta_u241);
#declare ta_u243 = ((-1.5)*ta_u139);
#declare ta_u244 = (ta_u242+ta_u243);
#declare ta_u245 = (0.5*ta_u147);
#declare ta_u246 = (ta_u244+ta_u245);
#declare ta_u247 = ((-2.5)*ta_u129);
#declare ta_u248 = (ta_u119+ta_u247);
#declare ta_u249 = (2*ta_u139);
#declare ta_u250 = (ta_u248+ta_u249);
#declare ta_u251 = ((-0.5)*ta_u147);
#declare ta_u252 = (ta_u250+ta_u251);
#declare ta_u253 = (ta_u212+ta_u232);
#declare ta_u254 = (1.5*ta_u139);
#declare ta_u255 = (ta_u225+ta_u254);
#declare ta_u256 = ((-1.5)*ta_u147);
#declare ta_u257 = (ta_u255+ta_u256);
#declare ta_u258 = (0.5*ta_u157);
#declare ta_u259 = (ta_u257+ta_u258);
#declare ta_u260 = ((-2.5)*ta_u139);
#declare ta_u261 = (ta_u129+ta_u260);
#declare ta_u262 = (2*ta_u147);
#declare ta_u263 = (ta_u261+ta_u262);
#declare ta_u264 = ((-0.5)*ta_u157);
#declare ta_u265 = (ta_u263+ta_u264);
#declare ta_u266 = (ta_u225+ta_u245);
#declare ta_u267 = (1.5*ta_u147);
#declare ta_u268 = (ta_u238+ta_u267);
#declare ta_u269 = ((-1.5)*ta_u157);
#declare ta_u270 = (ta_u268+ta_u269);
#declare ta_u271 = (0.5*ta_u167);
#declare ta_u272 = (ta_u270+ta_u271);
#declare ta_u273 = ((-2.5)*ta_u147);
#declare ta_u274 = (ta_u139+ta_u273);
#declare ta_u275 = (2*ta_u157);
#declare ta_u276 = (ta_u274+ta_u275);
#declare ta_u277 = ((-0.5)*ta_u167);
#declare ta_u278 = (ta_u276+ta_u277);
#declare ta_u279 = (ta_u238+ta_u258);
#declare ta_u280 = (1.5*ta_u157);
#declare ta_u281 = (ta_u251+ta_u280);
#declare ta_u282 = ((-1.5)*ta_u167);
#declare ta_u283 = (ta_u281+ta_u282);
#declare ta_u284 = (ta_u283+ta_u271);
#declare ta_u285 = ((-2.5)*ta_u157);
#declare ta_u286 = (ta_u147+ta_u285);
#declare ta_u287 = (2*ta_u167);
#declare ta_u288 = (ta_u286+ta_u287);
#declare ta_u289 = (ta_u288+ta_u277);
#declare ta_u290 = (ta_u251+ta_u271);
#declare ta_u291 = ((-0.5)*ta_u81);
#declare ta_u292 = (1.5*ta_u81);
#declare ta_u293 = (ta_u291+ta_u292);
#declare ta_u294 = ((-1.5)*ta_u91);
#declare ta_u295 = (ta_u293+ta_u294);
#declare ta_u296 = (0.5*ta_u101);
#declare ta_u297 = (ta_u295+ta_u296);
#declare ta_u298 = ((-2.5)*ta_u81);
#declare ta_u299 = (ta_u81+ta_u298);
#declare ta_u300 = (2*ta_u91);
#declare ta_u301 = (ta_u299+ta_u300);
#declare ta_u302 = ((-0.5)*ta_u101);
#declare ta_u303 = (ta_u301+ta_u302);
#declare ta_u304 = (0.5*ta_u91);
#declare ta_u305 = (ta_u291+ta_u304);
#declare ta_u306 = (1.5*ta_u91);
#declare ta_u307 = (ta_u291+ta_u306);
#declare ta_u308 = ((-1.5)*ta_u101);
#declare ta_u309 = (ta_u307+ta_u308);
#declare ta_u310 = (0.5*ta_u111);
#declare ta_u311 = (ta_u309+ta_u310);
#declare ta_u312 = ((-2.5)*ta_u91);
#declare ta_u313 = (ta_u81+ta_u312);
#declare ta_u314 = (2*ta_u101);
#declare ta_u315 = (ta_u313+ta_u314);
#declare ta_u316 = ((-0.5)*ta_u111);
#declare ta_u317 = (ta_u315+ta_u316);
#declare ta_u318 = (ta_u291+ta_u296);
#declare ta_u319 = ((-0.5)*ta_u91);
#declare ta_u320 = (1.5*ta_u101);
#declare ta_u321 = (ta_u319+ta_u320);
#declare ta_u322 = ((-1.5)*ta_u111);
#declare ta_u323 = (ta_u321+ta_u322);
#declare ta_u324 = (0.5*ta_u121);
#declare ta_u325 = (ta_u323+ta_u324);
#declare ta_u326 = ((-2.5)*ta_u101);
#declare ta_u327 = (ta_u91+ta_u326);
#declare ta_u328 = (2*ta_u111);
#declare ta_u329 = (ta_u327+ta_u328);
#declare ta_u330 = ((-0.5)*ta_u121);
#declare ta_u331 = (ta_u329+ta_u330);
#declare ta_u332 = (ta_u319+ta_u310);
#declare ta_u333 = (1.5*ta_u111);
#declare ta_u334 = (ta_u302+ta_u333);
#declare ta_u335 = ((-1.5)*ta_u121);
#declare ta_u336 = (ta_u334+ta_u335);
#declare ta_u337 = (0.5*ta_u131);
#declare ta_u338 = (ta_u336+ta_u337);
#declare ta_u339 = ((-2.5)*ta_u111);
#declare ta_u340 = (ta_u101+ta_u339);
#declare ta_u341 = (2*ta_u121);
#declare ta_u342 = (ta_u340+ta_u341);
#declare ta_u343 = ((-0.5)*ta_u131);
#declare ta_u344 = (ta_u342+ta_u343);
#declare ta_u345 = (ta_u302+ta_u324);
#declare ta_u346 = (1.5*ta_u121);
#declare ta_u347 = (ta_u316+ta_u346);
#declare ta_u348 = ((-1.5)*ta_u131);
#declare ta_u349 = (ta_u347+ta_u348);
#declare ta_u350 = (0.5*ta_u141);
#declare ta_u351 = (ta_u349+ta_u350);
#declare ta_u352 = ((-2.5)*ta_u121);
#declare ta_u353 = (ta_u111+ta_u352);
#declare ta_u354 = (2*ta_u131);
#declare ta_u355 = (ta_u353+ta_u354);
#declare ta_u356 = ((-0.5)*ta_u141);
#declare ta_u357 = (ta_u355+ta_u356);
#declare ta_u358 = (ta_u316+ta_u337);
#declare ta_u359 = (1.5*ta_u131);
#declare ta_u360 = (ta_u330+ta_u359);
#declare ta_u361 = ((-1.5)*ta_u141);
#declare ta_u362 = (ta_u360+ta_u361);
#declare ta_u363 = (0.5*ta_u149);
#declare ta_u364 = (ta_u362+ta_u363);
#declare ta_u365 = ((-2.5)*ta_u131);
#declare ta_u366 = (ta_u121+ta_u365);
#declare ta_u367 = (2*ta_u141);
#declare ta_u368 = (ta_u366+ta_u367);
#declare ta_u369 = ((-0.5)*ta_u149);
#declare ta_u370 = (ta_u368+ta_u369);
#declare ta_u371 = (ta_u330+ta_u350);
#declare ta_u372 = (1.5*ta_u141);
#declare ta_u373 = (ta_u343+ta_u372);
#declare ta_u374 = ((-1.5)*ta_u149);
#declare ta_u375 = (ta_u373+ta_u374);
#declare ta_u376 = (0.5*ta_u159);
#declare ta_u377 = (ta_u375+ta_u376);
#declare ta_u378 = ((-2.5)*ta_u141);
#declare ta_u379 = (ta_u131+ta_u378);
#declare ta_u380 = (2*ta_u149);
#declare ta_u381 = (ta_u379+ta_u380);
#declare ta_u382 = ((-0.5)*ta_u159);
#declare ta_u383 = (ta_u381+ta_u382);
#declare ta_u384 = (ta_u343+ta_u363);
#declare ta_u385 = (1.5*ta_u149);
#declare ta_u386 = (ta_u356+ta_u385);
#declare ta_u387 = ((-1.5)*ta_u159);
#declare ta_u388 = (ta_u386+ta_u387);
#declare ta_u389 = (0.5*ta_u169);
#declare ta_u390 = (ta_u388+ta_u389);
#declare ta_u391 = ((-2.5)*ta_u149);
#declare ta_u392 = (ta_u141+ta_u391);
#declare ta_u393 = (2*ta_u159);
#declare ta_u394 = (ta_u392+ta_u393);
#declare ta_u395 = ((-0.5)*ta_u169);
#declare ta_u396 = (ta_u394+ta_u395);
#declare ta_u397 = (ta_u356+ta_u376);
#declare ta_u398 = (1.5*ta_u159);
#declare ta_u399 = (ta_u369+ta_u398);
#declare ta_u400 = ((-1.5)*ta_u169);
#declare ta_u401 = (ta_u399+ta_u400);
#declare ta_u402 = (ta_u401+ta_u389);
#declare ta_u403 = ((-2.5)*ta_u159);
#declare ta_u404 = (ta_u149+ta_u403);
#declare ta_u405 = (2*ta_u169);
#declare ta_u406 = (ta_u404+ta_u405);
#declare ta_u407 = (ta_u406+ta_u395);
#declare ta_u408 = (ta_u369+ta_u389);
#declare ta_u409 = ((-0.5)*ta_u84);
#declare ta_u410 = (1.5*ta_u84);
#declare ta_u411 = (ta_u409+ta_u410);
#declare ta_u412 = ((-1.5)*ta_u94);
#declare ta_u413 = (ta_u411+ta_u412);
#declare ta_u414 = (0.5*ta_u104);
#declare ta_u415 = (ta_u413+ta_u414);
#declare ta_u416 = ((-2.5)*ta_u84);
#declare ta_u417 = (ta_u84+ta_u416);
#declare ta_u418 = (2*ta_u94);
#declare ta_u419 = (ta_u417+ta_u418);
#declare ta_u420 = ((-0.5)*ta_u104);
#declare ta_u421 = (ta_u419+ta_u420);
#declare ta_u422 = (0.5*ta_u94);
#declare ta_u423 = (ta_u409+ta_u422);
#declare ta_u424 = (1.5*ta_u94);
#declare ta_u425 = (ta_u409+ta_u424);
#declare ta_u426 = ((-1.5)*ta_u104);
#declare ta_u427 = (ta_u425+ta_u426);
#declare ta_u428 = (0.5*ta_u114);
#declare ta_u429 = (ta_u427+ta_u428);
#declare ta_u430 = ((-2.5)*ta_u94);
#declare ta_u431 = (ta_u84+ta_u430);
#declare ta_u432 = (2*ta_u104);
#declare ta_u433 = (ta_u431+ta_u432);
#declare ta_u434 = ((-0.5)*ta_u114);
#declare ta_u435 = (ta_u433+ta_u434);
#declare ta_u436 = (ta_u409+ta_u414);
#declare ta_u437 = ((-0.5)*ta_u94);
#declare ta_u438 = (1.5*ta_u104);
#declare ta_u439 = (ta_u437+ta_u438);
#declare ta_u440 = ((-1.5)*ta_u114);
#declare ta_u441 = (ta_u439+ta_u440);
#declare ta_u442 = (0.5*ta_u124);
#declare ta_u443 = (ta_u441+ta_u442);
#declare ta_u444 = ((-2.5)*ta_u104);
#declare ta_u445 = (ta_u94+ta_u444);
#declare ta_u446 = (2*ta_u114);
#declare ta_u447 = (ta_u445+ta_u446);
#declare ta_u448 = ((-0.5)*ta_u124);
#declare ta_u449 = (ta_u447+ta_u448);
#declare ta_u450 = (ta_u437+ta_u428);
#declare ta_u451 = (1.5*ta_u114);
#declare ta_u452 = (ta_u420+ta_u451);
#declare ta_u453 = ((-1.5)*ta_u124);
#declare ta_u454 = (ta_u452+ta_u453);
#declare ta_u455 = (0.5*ta_u134);
#declare ta_u456 = (ta_u454+ta_u455);
#declare ta_u457 = ((-2.5)*ta_u114);
#declare ta_u458 = (ta_u104+ta_u457);
#declare ta_u459 = (2*ta_u124);
#declare ta_u460 = (ta_u458+ta_u459);
#declare ta_u461 = ((-0.5)*ta_u134);
#declare ta_u462 = (ta_u460+ta_u461);
#declare ta_u463 = (ta_u420+ta_u442);
#declare ta_u464 = (1.5*ta_u124);
#declare ta_u465 = (ta_u434+ta_u464);
#declare ta_u466 = ((-1.5)*ta_u134);
#declare ta_u467 = (ta_u465+ta_u466);
#declare ta_u468 = (0.5*ta_u144);
#declare ta_u469 = (ta_u467+ta_u468);
#declare ta_u470 = ((-2.5)*ta_u124);
#declare ta_u471 = (ta_u114+ta_u470);
#declare ta_u472 = (2*ta_u134);
#declare ta_u473 = (ta_u471+ta_u472);
#declare ta_u474 = ((-0.5)*ta_u144);
#declare ta_u475 = (ta_u473+ta_u474);
#declare ta_u476 = (ta_u434+ta_u455);
#declare ta_u477 = (1.5*ta_u134);
#declare ta_u478 = (ta_u448+ta_u477);
#declare ta_u479 = ((-1.5)*ta_u144);
#declare ta_u480 = (ta_u478+ta_u479);
#declare ta_u481 = (0.5*ta_u152);
#declare ta_u482 = (ta_u480+ta_u481);
#declare ta_u483 = ((-2.5)*ta_u134);
#declare ta_u484 = (ta_u124+ta_u483);
#declare ta_u485 = (2*ta_u144);
#declare ta_u486 = (ta_u484+ta_u485);
#declare ta_u487 = ((-0.5)*ta_u152);
#declare ta_u488 = (ta_u486+ta_u487);
#declare ta_u489 = (ta_u448+ta_u468);
#declare ta_u490 = (1.5*ta_u144);
#declare ta_u491 = (ta_u461+ta_u490);
#declare ta_u492 = ((-1.5)*ta_u152);
#declare ta_u493 = (ta_u491+ta_u492);
#declare ta_u494 = (0.5*ta_u162);
#declare ta_u495 = (ta_u493+ta_u494);
#declare ta_u496 = ((-2.5)*ta_u144);
#declare ta_u497 = (ta_u134+ta_u496);
#declare ta_u498 = (2*ta_u152);
#declare ta_u499 = (ta_u497+ta_u498);
#declare ta_u500 = ((-0.5)*ta_u162);
#declare ta_u501 = (ta_u499+ta_u500);
#declare ta_u502 = (ta_u461+ta_u481);
#declare ta_u503 = (1.5*ta_u152);
#declare ta_u504 = (ta_u474+ta_u503);
#declare ta_u505 = ((-1.5)*ta_u162);
#declare ta_u506 = (ta_u504+ta_u505);
#declare ta_u507 = (0.5*ta_u172);
#declare ta_u508 = (ta_u506+ta_u507);
#declare ta_u509 = ((-2.5)*ta_u152);
#declare ta_u510 = (ta_u144+ta_u509);
#declare ta_u511 = (2*ta_u162);
#declare ta_u512 = (ta_u510+ta_u511);
#declare ta_u513 = ((-0.5)*ta_u172);
#declare ta_u514 = (ta_u512+ta_u513);
#declare ta_u515 = (ta_u474+ta_u494);
#declare ta_u516 = (1.5*ta_u162);
#declare ta_u517 = (ta_u487+ta_u516);
#declare ta_u518 = ((-1.5)*ta_u172);
#declare ta_u519 = (ta_u517+ta_u518);
#declare ta_u520 = (ta_u519+ta_u507);
#declare ta_u521 = ((-2.5)*ta_u162);
#declare ta_u522 = (ta_u152+ta_u521);
#declare ta_u523 = (2*ta_u172);
#declare ta_u524 = (ta_u522+ta_u523);
#declare ta_u525 = (ta_u524+ta_u513);
#declare ta_u526 = (ta_u487+ta_u507);
// texture value
#declare ta_value = function(x, y, z) {
  (0.5+(0.7*ta_fb72(((x*3)+0.2),((y*3)+0.4),((z*3)+0.37))))
}
// colour channel
#declare ta_c529 = function(ta_a0, ta_a1) {
  select((ta_a0-4),select((ta_a0-2),select((ta_a0-1),((((((ta_u179*ta_a1)+ta_u185)*ta_a1)+ta_u187)*ta_a1)+ta_u79),((((((ta_u193*ta_a1)+ta_u199)*ta_a1)+ta_u200)*ta_a1)+ta_u89)),select((ta_a0-3),((((((ta_u207*ta_a1)+ta_u213)*ta_a1)+ta_u214)*ta_a1)+ta_u99),((((((ta_u220*ta_a1)+ta_u226)*ta_a1)+ta_u227)*ta_a1)+ta_u109))),select((ta_a0-6),select((ta_a0-5),((((((ta_u233*ta_a1)+ta_u239)*ta_a1)+ta_u240)*ta_a1)+ta_u119),((((((ta_u246*ta_a1)+ta_u252)*ta_a1)+ta_u253)*ta_a1)+ta_u129)),select((ta_a0-7),((((((ta_u259*ta_a1)+ta_u265)*ta_a1)+ta_u266)*ta_a1)+ta_u139),select((ta_a0-8),((((((ta_u272*ta_a1)+ta_u278)*ta_a1)+ta_u279)*ta_a1)+ta_u147),((((((ta_u284*ta_a1)+ta_u289)*ta_a1)+ta_u290)*ta_a1)+ta_u157)))))
}
#declare ta_c528 = function(ta_a0, ta_a1) {
  ta_c529(ta_a1,
  (ta_a0-ta_a1))
}
#declare ta_c527 = function(ta_a0) {
  ta_c528(ta_a0,
  min(floor(ta_a0),8))
}
#declare ta_r = function(x, y, z) {
  ta_c527((9*min(max((0.5+(0.7*ta_fb72(((x*3)+0.2),((y*3)+0.4),((z*3)+0.37)))),0),1)))
}
// colour channel
#declare ta_c532 = function(ta_a0, ta_a1) {
  select((ta_a0-4),select((ta_a0-2),select((ta_a0-1),((((((ta_u297*ta_a1)+ta_u303)*ta_a1)+ta_u305)*ta_a1)+ta_u81),((((((ta_u311*ta_a1)+ta_u317)*ta_a1)+ta_u318)*ta_a1)+ta_u91)),select((ta_a0-3),((((((ta_u325*ta_a1)+ta_u331)*ta_a1)+ta_u332)*ta_a1)+ta_u101),((((((ta_u338*ta_a1)+ta_u344)*ta_a1)+ta_u345)*ta_a1)+ta_u111))),select((ta_a0-6),select((ta_a0-5),((((((ta_u351*ta_a1)+ta_u357)*ta_a1)+ta_u358)*ta_a1)+ta_u121),((((((ta_u364*ta_a1)+ta_u370)*ta_a1)+ta_u371)*ta_a1)+ta_u131)),select((ta_a0-7),((((((ta_u377*ta_a1)+ta_u383)*ta_a1)+ta_u384)*ta_a1)+ta_u141),select((ta_a0-8),((((((ta_u390*ta_a1)+ta_u396)*ta_a1)+ta_u397)*ta_a1)+ta_u149),((((((ta_u402*ta_a1)+ta_u407)*ta_a1)+ta_u408)*ta_a1)+ta_u159)))))
}
#declare ta_c531 = function(ta_a0, ta_a1) {
  ta_c532(ta_a1,
  (ta_a0-ta_a1))
}
#declare ta_c530 = function(ta_a0) {
  ta_c531(ta_a0,
  min(floor(ta_a0),8))
}
#declare ta_g = function(x, y, z) {
  ta_c530((9*min(max((0.5+(0.7*ta_fb72(((x*3)+0.2),((y*3)+0.4),((z*3)+0.37)))),0),1)))
}
// colour channel
#declare ta_c535 = function(ta_a0, ta_a1) {
  select((ta_a0-4),select((ta_a0-2),select((ta_a0-1),((((((ta_u415*ta_a1)+ta_u421)*ta_a1)+ta_u423)*ta_a1)+ta_u84),((((((ta_u429*ta_a1)+ta_u435)*ta_a1)+ta_u436)*ta_a1)+ta_u94)),select((ta_a0-3),((((((ta_u443*ta_a1)+ta_u449)*ta_a1)+ta_u450)*ta_a1)+ta_u104),((((((ta_u456*ta_a1)+ta_u462)*ta_a1)+ta_u463)*ta_a1)+ta_u114))),select((ta_a0-6),select((ta_a0-5),((((((ta_u469*ta_a1)+ta_u475)*ta_a1)+ta_u476)*ta_a1)+ta_u124),((((((ta_u482*ta_a1)+ta_u488)*ta_a1)+ta_u489)*ta_a1)+ta_u134)),select((ta_a0-7),((((((ta_u495*ta_a1)+ta_u501)*ta_a1)+ta_u502)*ta_a1)+ta_u144),select((ta_a0-8),((((((ta_u508*ta_a1)+ta_u514)*ta_a1)+ta_u515)*ta_a1)+ta_u152),((((((ta_u520*ta_a1)+ta_u525)*ta_a1)+ta_u526)*ta_a1)+ta_u162)))))
}
#declare ta_c534 = function(ta_a0, ta_a1) {
  ta_c535(ta_a1,
  (ta_a0-ta_a1))
}
#declare ta_c533 = function(ta_a0) {
  ta_c534(ta_a0,
  min(floor(ta_a0),8))
}
#declare ta_b = function(x, y, z) {
  ta_c533((9*min(max((0.5+(0.7*ta_fb72(((x*3)+0.2),((y*3)+0.4),((z*3)+0.37)))),0),1)))
}
// the colour, exactly: each channel clamped to [0,1] inside its function
// (a function pattern wraps values outside [0,1])
#declare ta_pigment = pigment {
  average
  pigment_map {
    [1 function { max(0, min(1, ta_r(x, y, z))) } color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [1 function { max(0, min(1, ta_g(x, y, z))) } color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [1 function { max(0, min(1, ta_b(x, y, z))) } color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
  }
}
#declare ta_normal = normal { function { ta_value(x, y, z) } }
