// texanim: texture functions for POV-Ray 3.7 (exact noise)
//   ta_value(x,y,z): the texture value; ta_r/_g/_b(x,y,z): its colour
//   ta_pigment: that colour as a pigment; ta_normal: the value as bumps
#ifndef (ntime) #declare ntime = 0; #end
// signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289
#declare ta_c71 = function(ta_a1, ta_a2, ta_a3) {
  (0.96*(ta_a1+(ta_a2*(ta_a3-ta_a1))))
}
#declare ta_c70 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6) {
  ta_c71((ta_a2+(ta_a3*(ta_a4-ta_a2))),
  (((ta_a1*ta_a1)*ta_a1)*((ta_a1*((ta_a1*6)-15))+10)),
  (ta_a5+(ta_a3*(ta_a6-ta_a5))))
}
#declare ta_c69 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7, ta_a8, ta_a9, ta_a10, ta_a11) {
  ta_c70(ta_a2,
  (ta_a3+(ta_a4*(ta_a5-ta_a3))),
  (((ta_a1*ta_a1)*ta_a1)*((ta_a1*((ta_a1*6)-15))+10)),
  (ta_a6+(ta_a4*(ta_a7-ta_a6))),
  (ta_a8+(ta_a4*(ta_a9-ta_a8))),
  (ta_a10+(ta_a4*(ta_a11-ta_a10))))
}
#declare ta_c68 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7, ta_a8, ta_a9, ta_a10, ta_a11) {
  ta_c69(ta_a3,
  ta_a4,
  select((ta_a1-7),select((ta_a1-3),select((ta_a1-1),(ta_a2+ta_a3),((-ta_a2)+ta_a3),(ta_a2-ta_a3)),((-ta_a2)-ta_a3),select((ta_a1-5),(ta_a2+ta_a4),((-ta_a2)+ta_a4),(ta_a2-ta_a4))),((-ta_a2)-ta_a4),select((ta_a1-11),select((ta_a1-9),(ta_a3+ta_a4),((-ta_a3)+ta_a4),(ta_a3-ta_a4)),((-ta_a3)-ta_a4),select((ta_a1-13),(ta_a2+ta_a3),((-ta_a3)+ta_a4),select((ta_a1-15),((-ta_a2)+ta_a3),((-ta_a3)-ta_a4))))),
  (((ta_a2*ta_a2)*ta_a2)*((ta_a2*((ta_a2*6)-15))+10)),
  select((ta_a5-7),select((ta_a5-3),select((ta_a5-1),((ta_a2-1)+ta_a3),((-(ta_a2-1))+ta_a3),((ta_a2-1)-ta_a3)),((-(ta_a2-1))-ta_a3),select((ta_a5-5),((ta_a2-1)+ta_a4),((-(ta_a2-1))+ta_a4),((ta_a2-1)-ta_a4))),((-(ta_a2-1))-ta_a4),select((ta_a5-11),select((ta_a5-9),(ta_a3+ta_a4),((-ta_a3)+ta_a4),(ta_a3-ta_a4)),((-ta_a3)-ta_a4),select((ta_a5-13),((ta_a2-1)+ta_a3),((-ta_a3)+ta_a4),select((ta_a5-15),((-(ta_a2-1))+ta_a3),((-ta_a3)-ta_a4))))),
  select((ta_a6-7),select((ta_a6-3),select((ta_a6-1),(ta_a2+(ta_a3-1)),((-ta_a2)+(ta_a3-1)),(ta_a2-(ta_a3-1))),((-ta_a2)-(ta_a3-1)),select((ta_a6-5),(ta_a2+ta_a4),((-ta_a2)+ta_a4),(ta_a2-ta_a4))),((-ta_a2)-ta_a4),select((ta_a6-11),select((ta_a6-9),((ta_a3-1)+ta_a4),((-(ta_a3-1))+ta_a4),((ta_a3-1)-ta_a4)),((-(ta_a3-1))-ta_a4),select((ta_a6-13),(ta_a2+(ta_a3-1)),((-(ta_a3-1))+ta_a4),select((ta_a6-15),((-ta_a2)+(ta_a3-1)),((-(ta_a3-1))-ta_a4))))),
  select((ta_a7-7),select((ta_a7-3),select((ta_a7-1),((ta_a2-1)+(ta_a3-1)),((-(ta_a2-1))+(ta_a3-1)),((ta_a2-1)-(ta_a3-1))),((-(ta_a2-1))-(ta_a3-1)),select((ta_a7-5),((ta_a2-1)+ta_a4),((-(ta_a2-1))+ta_a4),((ta_a2-1)-ta_a4))),((-(ta_a2-1))-ta_a4),select((ta_a7-11),select((ta_a7-9),((ta_a3-1)+ta_a4),((-(ta_a3-1))+ta_a4),((ta_a3-1)-ta_a4)),((-(ta_a3-1))-ta_a4),select((ta_a7-13),((ta_a2-1)+(ta_a3-1)),((-(ta_a3-1))+ta_a4),select((ta_a7-15),((-(ta_a2-1))+(ta_a3-1)),((-(ta_a3-1))-ta_a4))))),
  select((ta_a8-7),select((ta_a8-3),select((ta_a8-1),(ta_a2+ta_a3),((-ta_a2)+ta_a3),(ta_a2-ta_a3)),((-ta_a2)-ta_a3),select((ta_a8-5),(ta_a2+(ta_a4-1)),((-ta_a2)+(ta_a4-1)),(ta_a2-(ta_a4-1)))),((-ta_a2)-(ta_a4-1)),select((ta_a8-11),select((ta_a8-9),(ta_a3+(ta_a4-1)),((-ta_a3)+(ta_a4-1)),(ta_a3-(ta_a4-1))),((-ta_a3)-(ta_a4-1)),select((ta_a8-13),(ta_a2+ta_a3),((-ta_a3)+(ta_a4-1)),select((ta_a8-15),((-ta_a2)+ta_a3),((-ta_a3)-(ta_a4-1)))))),
  select((ta_a9-7),select((ta_a9-3),select((ta_a9-1),((ta_a2-1)+ta_a3),((-(ta_a2-1))+ta_a3),((ta_a2-1)-ta_a3)),((-(ta_a2-1))-ta_a3),select((ta_a9-5),((ta_a2-1)+(ta_a4-1)),((-(ta_a2-1))+(ta_a4-1)),((ta_a2-1)-(ta_a4-1)))),((-(ta_a2-1))-(ta_a4-1)),select((ta_a9-11),select((ta_a9-9),(ta_a3+(ta_a4-1)),((-ta_a3)+(ta_a4-1)),(ta_a3-(ta_a4-1))),((-ta_a3)-(ta_a4-1)),select((ta_a9-13),((ta_a2-1)+ta_a3),((-ta_a3)+(ta_a4-1)),select((ta_a9-15),((-(ta_a2-1))+ta_a3),((-ta_a3)-(ta_a4-1)))))),
  select((ta_a10-7),select((ta_a10-3),select((ta_a10-1),(ta_a2+(ta_a3-1)),((-ta_a2)+(ta_a3-1)),(ta_a2-(ta_a3-1))),((-ta_a2)-(ta_a3-1)),select((ta_a10-5),(ta_a2+(ta_a4-1)),((-ta_a2)+(ta_a4-1)),(ta_a2-(ta_a4-1)))),((-ta_a2)-(ta_a4-1)),select((ta_a10-11),select((ta_a10-9),((ta_a3-1)+(ta_a4-1)),((-(ta_a3-1))+(ta_a4-1)),((ta_a3-1)-(ta_a4-1))),((-(ta_a3-1))-(ta_a4-1)),select((ta_a10-13),(ta_a2+(ta_a3-1)),((-(ta_a3-1))+(ta_a4-1)),select((ta_a10-15),((-ta_a2)+(ta_a3-1)),((-(ta_a3-1))-(ta_a4-1)))))),
  select((ta_a11-7),select((ta_a11-3),select((ta_a11-1),((ta_a2-1)+(ta_a3-1)),((-(ta_a2-1))+(ta_a3-1)),((ta_a2-1)-(ta_a3-1))),((-(ta_a2-1))-(ta_a3-1)),select((ta_a11-5),((ta_a2-1)+(ta_a4-1)),((-(ta_a2-1))+(ta_a4-1)),((ta_a2-1)-(ta_a4-1)))),((-(ta_a2-1))-(ta_a4-1)),select((ta_a11-11),select((ta_a11-9),((ta_a3-1)+(ta_a4-1)),((-(ta_a3-1))+(ta_a4-1)),((ta_a3-1)-(ta_a4-1))),((-(ta_a3-1))-(ta_a4-1)),select((ta_a11-13),((ta_a2-1)+(ta_a3-1)),((-(ta_a3-1))+(ta_a4-1)),select((ta_a11-15),((-(ta_a2-1))+(ta_a3-1)),((-(ta_a3-1))-(ta_a4-1)))))))
}
#declare ta_c67 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7) {
  ta_c68(mod(mod((((34*ta_a1)+10)*ta_a1),289),16),
  ta_a2,
  ta_a3,
  ta_a4,
  mod(mod((((34*ta_a5)+10)*ta_a5),289),16),
  mod(mod((((34*ta_a6)+10)*ta_a6),289),16),
  mod(mod((((34*ta_a7)+10)*ta_a7),289),16),
  mod(mod((((34*ta_a1)+44)*(ta_a1+1)),289),16),
  mod(mod((((34*ta_a5)+44)*(ta_a5+1)),289),16),
  mod(mod((((34*ta_a6)+44)*(ta_a6+1)),289),16),
  mod(mod((((34*ta_a7)+44)*(ta_a7+1)),289),16))
}
#declare ta_c66 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6) {
  ta_c67((mod((((34*ta_a1)+10)*ta_a1),289)+ta_a2),
  ta_a3,
  ta_a4,
  ta_a5,
  (mod((((34*ta_a6)+10)*ta_a6),289)+ta_a2),
  (mod((((34*ta_a1)+44)*(ta_a1+1)),289)+ta_a2),
  (mod((((34*ta_a6)+44)*(ta_a6+1)),289)+ta_a2))
}
#declare ta_c65 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6) {
  ta_c66((mod((((34*ta_a1)+10)*ta_a1),289)+ta_a2),
  ta_a3,
  ta_a4,
  ta_a5,
  ta_a6,
  (mod((((34*ta_a1)+44)*(ta_a1+1)),289)+ta_a2))
}
#declare ta_sn0 = function(ta_a1, ta_a2, ta_a3, ta_a4) {
  ta_c65(mod((floor(ta_a1)+ta_a4),289),
  mod((floor(ta_a2)+ta_a4),289),
  mod((floor(ta_a3)+ta_a4),289),
  (ta_a1-floor(ta_a1)),
  (ta_a2-floor(ta_a2)),
  (ta_a3-floor(ta_a3)))
}
#declare ta_u72 = max(ntime,0);
#declare ta_u73 = min(ta_u72,1);
#declare ta_u74 = pow(ta_u73,4);
#declare ta_u75 = (1-ta_u74);
#declare ta_u76 = (0.1*ta_u75);
#declare ta_u77 = (0.02*ta_u74);
#declare ta_u78 = (ta_u76+ta_u77);
#declare ta_u79 = ((-0.5)*ta_u78);
#declare ta_u80 = (1.5*ta_u78);
#declare ta_u81 = (ta_u79+ta_u80);
#declare ta_u82 = pow(ta_u73,3.5);
#declare ta_u83 = (1-ta_u82);
#declare ta_u84 = (0.2*ta_u83);
#declare ta_u85 = (0.03*ta_u82);
#declare ta_u86 = (ta_u84+ta_u85);
#declare ta_u87 = ((-1.5)*ta_u86);
#declare ta_u88 = (ta_u81+ta_u87);
#declare ta_u89 = pow(ta_u73,3);
#declare ta_u90 = (1-ta_u89);
#declare ta_u91 = (0.1*ta_u90);
#declare ta_u92 = (0.04*ta_u89);
#declare ta_u93 = (ta_u91+ta_u92);
#declare ta_u94 = (0.5*ta_u93);
#declare ta_u95 = (ta_u88+ta_u94);
#declare ta_u96 = ((-2.5)*ta_u78);
#declare ta_u97 = (ta_u78+ta_u96);
#declare ta_u98 = (2*ta_u86);
#declare ta_u99 = (ta_u97+ta_u98);
#declare ta_u100 = ((-0.5)*ta_u93);
#declare ta_u101 = (ta_u99+ta_u100);
#declare ta_u102 = (0.5*ta_u86);
#declare ta_u103 = (ta_u79+ta_u102);
#declare ta_u104 = (1.5*ta_u86);
#declare ta_u105 = (ta_u79+ta_u104);
#declare ta_u106 = ((-1.5)*ta_u93);
#declare ta_u107 = (ta_u105+ta_u106);
#declare ta_u108 = pow(ta_u73,2.5);
#declare ta_u109 = (0.05*ta_u108);
#declare ta_u110 = (0.5*ta_u109);
#declare ta_u111 = (ta_u107+ta_u110);
#declare ta_u112 = ((-2.5)*ta_u86);
#declare ta_u113 = (ta_u78+ta_u112);
#declare ta_u114 = (2*ta_u93);
#declare ta_u115 = (ta_u113+ta_u114);
#declare ta_u116 = ((-0.5)*ta_u109);
#declare ta_u117 = (ta_u115+ta_u116);
#declare ta_u118 = (ta_u79+ta_u94);
#declare ta_u119 = ((-0.5)*ta_u86);
#declare ta_u120 = (1.5*ta_u93);
#declare ta_u121 = (ta_u119+ta_u120);
#declare ta_u122 = ((-1.5)*ta_u109);
#declare ta_u123 = (ta_u121+ta_u122);
#declare ta_u124 = pow(ta_u73,2);
#declare ta_u125 = (1-ta_u124);
#declare ta_u126 = (0.1*ta_u125);
#declare ta_u127 = (0.06*ta_u124);
#declare ta_u128 = (ta_u126+ta_u127);
#declare ta_u129 = (0.5*ta_u128);
#declare ta_u130 = (ta_u123+ta_u129);
#declare ta_u131 = ((-2.5)*ta_u93);
#declare ta_u132 = (ta_u86+ta_u131);
#declare ta_u133 = (2*ta_u109);
#declare ta_u134 = (ta_u132+ta_u133);
#declare ta_u135 = ((-0.5)*ta_u128);
#declare ta_u136 = (ta_u134+ta_u135);
#declare ta_u137 = (ta_u119+ta_u110);
#declare ta_u138 = (1.5*ta_u109);
#declare ta_u139 = (ta_u100+ta_u138);
#declare ta_u140 = ((-1.5)*ta_u128);
#declare ta_u141 = (ta_u139+ta_u140);
#declare ta_u142 = pow(ta_u73,1.6);
#declare ta_u143 = (1-ta_u142);
#declare ta_u144 = (0.6*ta_u143);
#declare ta_u145 = (0.07*ta_u142);
#declare ta_u146 = (ta_u144+ta_u145);
#declare ta_u147 = (0.5*ta_u146);
#declare ta_u148 = (ta_u141+ta_u147);
#declare ta_u149 = ((-2.5)*ta_u109);
#declare ta_u150 = (ta_u93+ta_u149);
#declare ta_u151 = (2*ta_u128);
#declare ta_u152 = (ta_u150+ta_u151);
#declare ta_u153 = ((-0.5)*ta_u146);
#declare ta_u154 = (ta_u152+ta_u153);
#declare ta_u155 = (ta_u100+ta_u129);
#declare ta_u156 = (1.5*ta_u128);
#declare ta_u157 = (ta_u116+ta_u156);
#declare ta_u158 = ((-1.5)*ta_u146);
#declare ta_u159 = (ta_u157+ta_u158);
#declare ta_u160 = pow(ta_u73,1.3);
#declare ta_u161 = (1-ta_u160);
#declare ta_u162 = (0.9*ta_u161);
#declare ta_u163 = (0.08*ta_u160);
#declare ta_u164 = (ta_u162+ta_u163);
#declare ta_u165 = (0.5*ta_u164);
#declare ta_u166 = (ta_u159+ta_u165);
#declare ta_u167 = ((-2.5)*ta_u128);
#declare ta_u168 = (ta_u109+ta_u167);
#declare ta_u169 = (2*ta_u146);
#declare ta_u170 = (ta_u168+ta_u169);
#declare ta_u171 = ((-0.5)*ta_u164);
#declare ta_u172 = (ta_u170+ta_u171);
#declare ta_u173 = (ta_u116+ta_u147);
#declare ta_u174 = (1.5*ta_u146);
#declare ta_u175 = (ta_u135+ta_u174);
#declare ta_u176 = ((-1.5)*ta_u164);
#declare ta_u177 = (ta_u175+ta_u176);
#declare ta_u178 = (1-ta_u73);
#declare ta_u179 = (0.09*ta_u73);
#declare ta_u180 = (ta_u178+ta_u179);
#declare ta_u181 = (0.5*ta_u180);
#declare ta_u182 = (ta_u177+ta_u181);
#declare ta_u183 = ((-2.5)*ta_u146);
#declare ta_u184 = (ta_u128+ta_u183);
#declare ta_u185 = (2*ta_u164);
#declare ta_u186 = (ta_u184+ta_u185);
#declare ta_u187 = ((-0.5)*ta_u180);
#declare ta_u188 = (ta_u186+ta_u187);
#declare ta_u189 = (ta_u135+ta_u165);
#declare ta_u190 = (1.5*ta_u164);
#declare ta_u191 = (ta_u153+ta_u190);
#declare ta_u192 = ((-1.5)*ta_u180);
#declare ta_u193 = (ta_u191+ta_u192);
#declare ta_u194 = pow(ta_u73,0.7);
#declare ta_u195 = (1-ta_u194);
#declare ta_u196 = (0.9*ta_u195);
#declare ta_u197 = (0.1*ta_u194);
#declare ta_u198 = (ta_u196+ta_u197);
#declare ta_u199 = (0.5*ta_u198);
#declare ta_u200 = (ta_u193+ta_u199);
#declare ta_u201 = ((-2.5)*ta_u164);
#declare ta_u202 = (ta_u146+ta_u201);
#declare ta_u203 = (2*ta_u180);
#declare ta_u204 = (ta_u202+ta_u203);
#declare ta_u205 = ((-0.5)*ta_u198);
#declare ta_u206 = (ta_u204+ta_u205);
#declare ta_u207 = (ta_u153+ta_u181);
#declare ta_u208 = (1.5*ta_u180);
#declare ta_u209 = (ta_u171+ta_u208);
#declare ta_u210 = ((-1.5)*ta_u198);
#declare ta_u211 = (ta_u209+ta_u210);
#declare ta_u212 = pow(ta_u73,0.5);
#declare ta_u213 = (1-ta_u212);
#declare ta_u214 = (0.7*ta_u213);
#declare ta_u215 = (0.11*ta_u212);
#declare ta_u216 = (ta_u214+ta_u215);
#declare ta_u217 = (0.5*ta_u216);
#declare ta_u218 = (ta_u211+ta_u217);
#declare ta_u219 = ((-2.5)*ta_u180);
#declare ta_u220 = (ta_u164+ta_u219);
#declare ta_u221 = (2*ta_u198);
#declare ta_u222 = (ta_u220+ta_u221);
#declare ta_u223 = ((-0.5)*ta_u216);
#declare ta_u224 = (ta_u222+ta_u223);
#declare ta_u225 = (ta_u171+ta_u199);
#declare ta_u226 = (1.5*ta_u198);
#declare ta_u227 = (ta_u187+ta_u226);
#declare ta_u228 = ((-1.5)*ta_u216);
#declare ta_u229 = (ta_u227+ta_u228);
#declare ta_u230 = (ta_u229+ta_u217);
#declare ta_u231 = ((-2.5)*ta_u198);
#declare ta_u232 = (ta_u180+ta_u231);
#declare ta_u233 = (2*ta_u216);
#declare ta_u234 = (ta_u232+ta_u233);
#declare ta_u235 = (ta_u234+ta_u223);
#declare ta_u236 = (ta_u187+ta_u217);
#declare ta_u237 = ((-0.5)*ta_u77);
#declare ta_u238 = (1.5*ta_u77);
#declare ta_u239 = (ta_u237+ta_u238);
#declare ta_u240 = (0.1*ta_u83);
#declare ta_u241 = (ta_u240+ta_u85);
#declare ta_u242 = ((-1.5)*ta_u241);
#declare ta_u243 = (ta_u239+ta_u242);
#declare ta_u244 = (0.3*ta_u90);
#declare ta_u245 = (ta_u244+ta_u92);
#declare ta_u246 = (0.5*ta_u245);
#declare ta_u247 = (ta_u243+ta_u246);
#declare ta_u248 = ((-2.5)*ta_u77);
#declare ta_u249 = (ta_u77+ta_u248);
#declare ta_u250 = (2*ta_u241);
#declare ta_u251 = (ta_u249+ta_u250);
#declare ta_u252 = ((-0.5)*ta_u245);
#declare ta_u253 = (ta_u251+ta_u252);
#declare ta_u254 = (0.5*ta_u241);
#declare ta_u255 = (ta_u237+ta_u254);
#declare ta_u256 = (1.5*ta_u241);
#declare ta_u257 = (ta_u237+ta_u256);
#declare ta_u258 = ((-1.5)*ta_u245);
#declare ta_u259 = (ta_u257+ta_u258);
#declare ta_u260 = (1-ta_u108);
#declare ta_u261 = (0.6*ta_u260);
#declare ta_u262 = (ta_u261+ta_u109);
#declare ta_u263 = (0.5*ta_u262);
#declare ta_u264 = (ta_u259+ta_u263);
#declare ta_u265 = ((-2.5)*ta_u241);
#declare ta_u266 = (ta_u77+ta_u265);
#declare ta_u267 = (2*ta_u245);
#declare ta_u268 = (ta_u266+ta_u267);
#declare ta_u269 = ((-0.5)*ta_u262);
#declare ta_u270 = (ta_u268+ta_u269);
#declare ta_u271 = (ta_u237+ta_u246);
#declare ta_u272 = ((-0.5)*ta_u241);
#declare ta_u273 = (1.5*ta_u245);
#declare ta_u274 = (ta_u272+ta_u273);
#declare ta_u275 = ((-1.5)*ta_u262);
#declare ta_u276 = (ta_u274+ta_u275);
#declare ta_u277 = (0.7*ta_u125);
#declare ta_u278 = (ta_u277+ta_u127);
#declare ta_u279 = (0.5*ta_u278);
#declare ta_u280 = (ta_u276+ta_u279);
#declare ta_u281 = ((-2.5)*ta_u245);
#declare ta_u282 = (ta_u241+ta_u281);
#declare ta_u283 = (2*ta_u262);
#declare ta_u284 = (ta_u282+ta_u283);
#declare ta_u285 = ((-0.5)*ta_u278);
#declare ta_u286 = (ta_u284+ta_u285);
#declare ta_u287 = (ta_u272+ta_u263);
#declare ta_u288 = (1.5*ta_u262);
#declare ta_u289 = (ta_u252+ta_u288);
#declare ta_u290 = ((-1.5)*ta_u278);
#declare ta_u291 = (ta_u289+ta_u290);
#declare ta_u292 = (0.8*ta_u143);
#declare ta_u293 = (ta_u292+ta_u145);
#declare ta_u294 = (0.5*ta_u293);
#declare ta_u295 = (ta_u291+ta_u294);
#declare ta_u296 = ((-2.5)*ta_u262);
#declare ta_u297 = (ta_u245+ta_u296);
#declare ta_u298 = (2*ta_u278);
#declare ta_u299 = (ta_u297+ta_u298);
#declare ta_u300 = ((-0.5)*ta_u293);
#declare ta_u301 = (ta_u299+ta_u300);
#declare ta_u302 = (ta_u252+ta_u279);
#declare ta_u303 = (1.5*ta_u278);
#declare ta_u304 = (ta_u269+ta_u303);
#declare ta_u305 = ((-1.5)*ta_u293);
#declare ta_u306 = (ta_u304+ta_u305);
#declare ta_u307 = (0.8*ta_u161);
#declare ta_u308 = (ta_u307+ta_u163);
#declare ta_u309 = (0.5*ta_u308);
#declare ta_u310 = (ta_u306+ta_u309);
#declare ta_u311 = ((-2.5)*ta_u278);
#declare ta_u312 = (ta_u262+ta_u311);
#declare ta_u313 = (2*ta_u293);
#declare ta_u314 = (ta_u312+ta_u313);
#declare ta_u315 = ((-0.5)*ta_u308);
#declare ta_u316 = (ta_u314+ta_u315);
#declare ta_u317 = (ta_u269+ta_u294);
#declare ta_u318 = (1.5*ta_u293);
#declare ta_u319 = (ta_u285+ta_u318);
#declare ta_u320 = ((-1.5)*ta_u308);
#declare ta_u321 = (ta_u319+ta_u320);
#declare ta_u322 = (0.5*ta_u178);
#declare ta_u323 = (ta_u322+ta_u179);
#declare ta_u324 = (0.5*ta_u323);
#declare ta_u325 = (ta_u321+ta_u324);
#declare ta_u326 = ((-2.5)*ta_u293);
#declare ta_u327 = (ta_u278+ta_u326);
#declare ta_u328 = (2*ta_u308);
#declare ta_u329 = (ta_u327+ta_u328);
#declare ta_u330 = ((-0.5)*ta_u323);
#declare ta_u331 = (ta_u329+ta_u330);
#declare ta_u332 = (ta_u285+ta_u309);
#declare ta_u333 = (1.5*ta_u308);
#declare ta_u334 = (ta_u300+ta_u333);
#declare ta_u335 = ((-1.5)*ta_u323);
#declare ta_u336 = (ta_u334+ta_u335);
#declare ta_u337 = (0.2*ta_u195);
#declare ta_u338 = (ta_u337+ta_u197);
#declare ta_u339 = (0.5*ta_u338);
#declare ta_u340 = (ta_u336+ta_u339);
#declare ta_u341 = ((-2.5)*ta_u308);
#declare ta_u342 = (ta_u293+ta_u341);
#declare ta_u343 = (2*ta_u323);
#declare ta_u344 = (ta_u342+ta_u343);
#declare ta_u345 = ((-0.5)*ta_u338);
#declare ta_u346 = (ta_u344+ta_u345);
#declare ta_u347 = (ta_u300+ta_u324);
#declare ta_u348 = (1.5*ta_u323);
#declare ta_u349 = (ta_u315+ta_u348);
#declare ta_u350 = ((-1.5)*ta_u338);
#declare ta_u351 = (ta_u349+ta_u350);
#declare ta_u352 = (0.5*ta_u215);
#declare ta_u353 = (ta_u351+ta_u352);
#declare ta_u354 = ((-2.5)*ta_u323);
#declare ta_u355 = (ta_u308+ta_u354);
#declare ta_u356 = (2*ta_u338);
#declare ta_u357 = (ta_u355+ta_u356);
#declare ta_u358 = ((-0.5)*ta_u215);
#declare ta_u359 = (ta_u357+ta_u358);
#declare ta_u360 = (ta_u315+ta_u339);
#declare ta_u361 = (1.5*ta_u338);
#declare ta_u362 = (ta_u330+ta_u361);
#declare ta_u363 = ((-1.5)*ta_u215);
#declare ta_u364 = (ta_u362+ta_u363);
#declare ta_u365 = (ta_u364+ta_u352);
#declare ta_u366 = ((-2.5)*ta_u338);
#declare ta_u367 = (ta_u323+ta_u366);
#declare ta_u368 = (2*ta_u215);
#declare ta_u369 = (ta_u367+ta_u368);
#declare ta_u370 = (ta_u369+ta_u358);
#declare ta_u371 = (ta_u330+ta_u352);
#declare ta_u372 = (0.3*ta_u75);
#declare ta_u373 = (0.05*ta_u74);
#declare ta_u374 = (ta_u372+ta_u373);
#declare ta_u375 = ((-0.5)*ta_u374);
#declare ta_u376 = (1.5*ta_u374);
#declare ta_u377 = (ta_u375+ta_u376);
#declare ta_u378 = (0.6*ta_u83);
#declare ta_u379 = (0.06*ta_u82);
#declare ta_u380 = (ta_u378+ta_u379);
#declare ta_u381 = ((-1.5)*ta_u380);
#declare ta_u382 = (ta_u377+ta_u381);
#declare ta_u383 = (0.8*ta_u90);
#declare ta_u384 = (0.07*ta_u89);
#declare ta_u385 = (ta_u383+ta_u384);
#declare ta_u386 = (0.5*ta_u385);
#declare ta_u387 = (ta_u382+ta_u386);
#declare ta_u388 = ((-2.5)*ta_u374);
#declare ta_u389 = (ta_u374+ta_u388);
#declare ta_u390 = (2*ta_u380);
#declare ta_u391 = (ta_u389+ta_u390);
#declare ta_u392 = ((-0.5)*ta_u385);
#declare ta_u393 = (ta_u391+ta_u392);
#declare ta_u394 = (0.5*ta_u380);
#declare ta_u395 = (ta_u375+ta_u394);
#declare ta_u396 = (1.5*ta_u380);
#declare ta_u397 = (ta_u375+ta_u396);
#declare ta_u398 = ((-1.5)*ta_u385);
#declare ta_u399 = (ta_u397+ta_u398);
#declare ta_u400 = (0.7*ta_u260);
#declare ta_u401 = (0.08*ta_u108);
#declare ta_u402 = (ta_u400+ta_u401);
#declare ta_u403 = (0.5*ta_u402);
#declare ta_u404 = (ta_u399+ta_u403);
#declare ta_u405 = ((-2.5)*ta_u380);
#declare ta_u406 = (ta_u374+ta_u405);
#declare ta_u407 = (2*ta_u385);
#declare ta_u408 = (ta_u406+ta_u407);
#declare ta_u409 = ((-0.5)*ta_u402);
#declare ta_u410 = (ta_u408+ta_u409);
#declare ta_u411 = (ta_u375+ta_u386);
#declare ta_u412 = ((-0.5)*ta_u380);
#declare ta_u413 = (1.5*ta_u385);
#declare ta_u414 = (ta_u412+ta_u413);
#declare ta_u415 = ((-1.5)*ta_u402);
#declare ta_u416 = (ta_u414+ta_u415);
#declare ta_u417 = (0.3*ta_u125);
#declare ta_u418 = (0.09*ta_u124);
#declare ta_u419 = (ta_u417+ta_u418);
#declare ta_u420 = (0.5*ta_u419);
#declare ta_u421 = (ta_u416+ta_u420);
#declare ta_u422 = ((-2.5)*ta_u385);
#declare ta_u423 = (ta_u380+ta_u422);
#declare ta_u424 = (2*ta_u402);
#declare ta_u425 = (ta_u423+ta_u424);
#declare ta_u426 = ((-0.5)*ta_u419);
#declare ta_u427 = (ta_u425+ta_u426);
#declare ta_u428 = (ta_u412+ta_u403);
#declare ta_u429 = (1.5*ta_u402);
#declare ta_u430 = (ta_u392+ta_u429);
#declare ta_u431 = ((-1.5)*ta_u419);
#declare ta_u432 = (ta_u430+ta_u431);
#declare ta_u433 = (0.1*ta_u143);
#declare ta_u434 = (0.1*ta_u142);
#declare ta_u435 = (ta_u433+ta_u434);
#declare ta_u436 = (0.5*ta_u435);
#declare ta_u437 = (ta_u432+ta_u436);
#declare ta_u438 = ((-2.5)*ta_u402);
#declare ta_u439 = (ta_u385+ta_u438);
#declare ta_u440 = (2*ta_u419);
#declare ta_u441 = (ta_u439+ta_u440);
#declare ta_u442 = ((-0.5)*ta_u435);
#declare ta_u443 = (ta_u441+ta_u442);
#declare ta_u444 = (ta_u392+ta_u420);
#declare ta_u445 = (1.5*ta_u419);
#declare ta_u446 = (ta_u409+ta_u445);
#declare ta_u447 = ((-1.5)*ta_u435);
#declare ta_u448 = (ta_u446+ta_u447);
#declare ta_u449 = (0.1*ta_u161);
#declare ta_u450 = (0.11*ta_u160);
#declare ta_u451 = (ta_u449+ta_u450);
#declare ta_u452 = (0.5*ta_u451);
#declare ta_u453 = (ta_u448+ta_u452);
#declare ta_u454 = ((-2.5)*ta_u419);
#declare ta_u455 = (ta_u402+ta_u454);
#declare ta_u456 = (2*ta_u435);
#declare ta_u457 = (ta_u455+ta_u456);
#declare ta_u458 = ((-0.5)*ta_u451);
#declare ta_u459 = (ta_u457+ta_u458);
#declare ta_u460 = (ta_u409+ta_u436);
#declare ta_u461 = (1.5*ta_u435);
#declare ta_u462 = (ta_u426+ta_u461);
#declare ta_u463 = ((-1.5)*ta_u451);
#declare ta_u464 = (ta_u462+ta_u463);
#declare ta_u465 = (0.12*ta_u73);
#declare ta_u466 = (0.5*ta_u465);
#declare ta_u467 = (ta_u464+ta_u466);
#declare ta_u468 = ((-2.5)*ta_u435);
#declare ta_u469 = (ta_u419+ta_u468);
#declare ta_u470 = (2*ta_u451);
#declare ta_u471 = (ta_u469+ta_u470);
#declare ta_u472 = ((-0.5)*ta_u465);
#declare ta_u473 = (ta_u471+ta_u472);
#declare ta_u474 = (ta_u426+ta_u452);
#declare ta_u475 = (1.5*ta_u451);
#declare ta_u476 = (ta_u442+ta_u475);
#declare ta_u477 = ((-1.5)*ta_u465);
#declare ta_u478 = (ta_u476+ta_u477);
#declare ta_u479 = (0.1*ta_u195);
#declare ta_u480 = (0.13*ta_u194);
#declare ta_u481 = (ta_u479+ta_u480);
#declare ta_u482 = (0.5*ta_u481);
#declare ta_u483 = (ta_u478+ta_u482);
#declare ta_u484 = ((-2.5)*ta_u451);
#declare ta_u485 = (ta_u435+ta_u484);
#declare ta_u486 = (2*ta_u465);
#declare ta_u487 = (ta_u485+ta_u486);
#declare ta_u488 = ((-0.5)*ta_u481);
#declare ta_u489 = (ta_u487+ta_u488);
#declare ta_u490 = (ta_u442+ta_u466);
#declare ta_u491 = (1.5*ta_u465);
#declare ta_u492 = (ta_u458+ta_u491);
#declare ta_u493 = ((-1.5)*ta_u481);
#declare ta_u494 = (ta_u492+ta_u493);
#declare ta_u495 = (0.2*ta_u213);
#declare ta_u496 = (0.14*ta_u212);
#declare ta_u497 = (ta_u495+ta_u496);
#declare ta_u498 = (0.5*ta_u497);
#declare ta_u499 = (ta_u494+ta_u498);
#declare ta_u500 = ((-2.5)*ta_u465);
#declare ta_u501 = (ta_u451+ta_u500);
#declare ta_u502 = (2*ta_u481);
#declare ta_u503 = (ta_u501+ta_u502);
#declare ta_u504 = ((-0.5)*ta_u497);
#declare ta_u505 = (ta_u503+ta_u504);
#declare ta_u506 = (ta_u458+ta_u482);
#declare ta_u507 = (1.5*ta_u481);
#declare ta_u508 = (ta_u472+ta_u507);
#declare ta_u509 = ((-1.5)*ta_u497);
#declare ta_u510 = (ta_u508+ta_u509);
#declare ta_u511 = (ta_u510+ta_u498);
#declare ta_u512 = ((-2.5)*ta_u481);
#declare ta_u513 = (ta_u465+ta_u512);
#declare ta_u514 = (2*ta_u497);
#declare ta_u515 = (ta_u513+ta_u514);
#declare ta_u516 = (ta_u515+ta_u504);
#declare ta_u517 = (ta_u472+ta_u498);
// texture value
#declare ta_c518 = function(ta_a1, ta_a2, ta_a3) {
  (0.5+(0.7*(((((ta_sn0(ta_a1,ta_a2,ta_a3,0)+(0.5*ta_sn0((ta_a1*2),(ta_a2*2),(ta_a3*2),1)))+(0.25*ta_sn0((ta_a1*4),(ta_a2*4),(ta_a3*4),2)))+(0.125*ta_sn0((ta_a1*8),(ta_a2*8),(ta_a3*8),3)))+(0.0625*ta_sn0((ta_a1*16),(ta_a2*16),(ta_a3*16),4)))+(0.03125*ta_sn0((ta_a1*32),(ta_a2*32),(ta_a3*32),5)))))
}
#declare ta_value = function(x, y, z) {
  ta_c518(((x*3)+0.2),
  ((y*3)+0.4),
  ((z*3)+0.37))
}
// colour channel
#declare ta_c521 = function(ta_a1, ta_a2) {
  select((ta_a2-4),select((ta_a2-2),select((ta_a2-1),((((((ta_u95*(ta_a1-ta_a2))+ta_u101)*(ta_a1-ta_a2))+ta_u103)*(ta_a1-ta_a2))+ta_u78),((((((ta_u111*(ta_a1-ta_a2))+ta_u117)*(ta_a1-ta_a2))+ta_u118)*(ta_a1-ta_a2))+ta_u86)),select((ta_a2-3),((((((ta_u130*(ta_a1-ta_a2))+ta_u136)*(ta_a1-ta_a2))+ta_u137)*(ta_a1-ta_a2))+ta_u93),((((((ta_u148*(ta_a1-ta_a2))+ta_u154)*(ta_a1-ta_a2))+ta_u155)*(ta_a1-ta_a2))+ta_u109))),select((ta_a2-6),select((ta_a2-5),((((((ta_u166*(ta_a1-ta_a2))+ta_u172)*(ta_a1-ta_a2))+ta_u173)*(ta_a1-ta_a2))+ta_u128),((((((ta_u182*(ta_a1-ta_a2))+ta_u188)*(ta_a1-ta_a2))+ta_u189)*(ta_a1-ta_a2))+ta_u146)),select((ta_a2-7),((((((ta_u200*(ta_a1-ta_a2))+ta_u206)*(ta_a1-ta_a2))+ta_u207)*(ta_a1-ta_a2))+ta_u164),select((ta_a2-8),((((((ta_u218*(ta_a1-ta_a2))+ta_u224)*(ta_a1-ta_a2))+ta_u225)*(ta_a1-ta_a2))+ta_u180),((((((ta_u230*(ta_a1-ta_a2))+ta_u235)*(ta_a1-ta_a2))+ta_u236)*(ta_a1-ta_a2))+ta_u198)))))
}
#declare ta_c520 = function(ta_a1) {
  ta_c521(ta_a1,
  min(floor(ta_a1),8))
}
#declare ta_c519 = function(ta_a1) {
  ta_c520((9*min(max(ta_a1,0),1)))
}
#declare ta_r = function(x, y, z) {
  ta_c519(ta_value(x,y,z))
}
// colour channel
#declare ta_c524 = function(ta_a1, ta_a2) {
  select((ta_a2-4),select((ta_a2-2),select((ta_a2-1),((((((ta_u247*(ta_a1-ta_a2))+ta_u253)*(ta_a1-ta_a2))+ta_u255)*(ta_a1-ta_a2))+ta_u77),((((((ta_u264*(ta_a1-ta_a2))+ta_u270)*(ta_a1-ta_a2))+ta_u271)*(ta_a1-ta_a2))+ta_u241)),select((ta_a2-3),((((((ta_u280*(ta_a1-ta_a2))+ta_u286)*(ta_a1-ta_a2))+ta_u287)*(ta_a1-ta_a2))+ta_u245),((((((ta_u295*(ta_a1-ta_a2))+ta_u301)*(ta_a1-ta_a2))+ta_u302)*(ta_a1-ta_a2))+ta_u262))),select((ta_a2-6),select((ta_a2-5),((((((ta_u310*(ta_a1-ta_a2))+ta_u316)*(ta_a1-ta_a2))+ta_u317)*(ta_a1-ta_a2))+ta_u278),((((((ta_u325*(ta_a1-ta_a2))+ta_u331)*(ta_a1-ta_a2))+ta_u332)*(ta_a1-ta_a2))+ta_u293)),select((ta_a2-7),((((((ta_u340*(ta_a1-ta_a2))+ta_u346)*(ta_a1-ta_a2))+ta_u347)*(ta_a1-ta_a2))+ta_u308),select((ta_a2-8),((((((ta_u353*(ta_a1-ta_a2))+ta_u359)*(ta_a1-ta_a2))+ta_u360)*(ta_a1-ta_a2))+ta_u323),((((((ta_u365*(ta_a1-ta_a2))+ta_u370)*(ta_a1-ta_a2))+ta_u371)*(ta_a1-ta_a2))+ta_u338)))))
}
#declare ta_c523 = function(ta_a1) {
  ta_c524(ta_a1,
  min(floor(ta_a1),8))
}
#declare ta_c522 = function(ta_a1) {
  ta_c523((9*min(max(ta_a1,0),1)))
}
#declare ta_g = function(x, y, z) {
  ta_c522(ta_value(x,y,z))
}
// colour channel
#declare ta_c527 = function(ta_a1, ta_a2) {
  select((ta_a2-4),select((ta_a2-2),select((ta_a2-1),((((((ta_u387*(ta_a1-ta_a2))+ta_u393)*(ta_a1-ta_a2))+ta_u395)*(ta_a1-ta_a2))+ta_u374),((((((ta_u404*(ta_a1-ta_a2))+ta_u410)*(ta_a1-ta_a2))+ta_u411)*(ta_a1-ta_a2))+ta_u380)),select((ta_a2-3),((((((ta_u421*(ta_a1-ta_a2))+ta_u427)*(ta_a1-ta_a2))+ta_u428)*(ta_a1-ta_a2))+ta_u385),((((((ta_u437*(ta_a1-ta_a2))+ta_u443)*(ta_a1-ta_a2))+ta_u444)*(ta_a1-ta_a2))+ta_u402))),select((ta_a2-6),select((ta_a2-5),((((((ta_u453*(ta_a1-ta_a2))+ta_u459)*(ta_a1-ta_a2))+ta_u460)*(ta_a1-ta_a2))+ta_u419),((((((ta_u467*(ta_a1-ta_a2))+ta_u473)*(ta_a1-ta_a2))+ta_u474)*(ta_a1-ta_a2))+ta_u435)),select((ta_a2-7),((((((ta_u483*(ta_a1-ta_a2))+ta_u489)*(ta_a1-ta_a2))+ta_u490)*(ta_a1-ta_a2))+ta_u451),select((ta_a2-8),((((((ta_u499*(ta_a1-ta_a2))+ta_u505)*(ta_a1-ta_a2))+ta_u506)*(ta_a1-ta_a2))+ta_u465),((((((ta_u511*(ta_a1-ta_a2))+ta_u516)*(ta_a1-ta_a2))+ta_u517)*(ta_a1-ta_a2))+ta_u481)))))
}
#declare ta_c526 = function(ta_a1) {
  ta_c527(ta_a1,
  min(floor(ta_a1),8))
}
#declare ta_c525 = function(ta_a1) {
  ta_c526((9*min(max(ta_a1,0),1)))
}
#declare ta_b = function(x, y, z) {
  ta_c525(ta_value(x,y,z))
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
#declare ta_normal = normal { function { max(0, min(1, ta_value(x, y, z))) } }
