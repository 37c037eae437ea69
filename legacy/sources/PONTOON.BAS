1 CLOSE
2 DEFDBL A-Z: DEFINT I-J
3 DIM AI(150), K(150, 4), F(150), KK(150), P(150), AF(150), M(150), EI(150), T1(150), T2(150), M1(150), M2(150), TL(150), TR(150), ML(150), MR(150), T(150), J(150), Y(150), RT(150), KA(150, 4), KB(4, 4), R(100), FA(150), TT(150)
4 COLOR 7, 1: CLS : J$(0) = "fixed (-)": J$(1) = "pin": J$(2) = "fixed (+)": S$(1) = "SYMMETRIC STRUCTURE": S$(2) = "ANTISYMMETRIC STRUCTURE": S$(3) = "BEAM ON ELASTIC FOUNDATION"
5 PRINT " **BEGINNING THE PROGRAM **"
6 OPEN "I", 1, "PONT.DAT": PRINT
7 LINE INPUT #1, D$: M0 = VAL(D$)
8 LINE INPUT #1, D$: N = VAL(D$)
9 LINE INPUT #1, D$: EE = VAL(D$)
10 LINE INPUT #1, D$: M2 = VAL(D$)
11 IF M2 = 1 THEN INPUT #1, AI: FOR I = 1 TO N - 1: AI(I) = AI: NEXT ELSE FOR I = 1 TO N - 1: INPUT #1, AI(I): NEXT I
12 LINE INPUT #1, D$: M3 = VAL(D$)
13 IF M3 = 1 THEN INPUT #1, KK: FOR I = 1 TO N - 1: KK(I) = KK: NEXT ELSE FOR I = 1 TO N - 1: INPUT #1, KK(I): NEXT
14 LINE INPUT #1, D$: T1 = ABS(VAL(D$))
15 LINE INPUT #1, D$: T2 = -ABS(VAL(D$))
16 LINE INPUT #1, D$: L = ABS(VAL(D$))
17 INPUT #1, M6, M7, M8, M9, M10
18 LINE INPUT #1, D$
19 IF M9 = 1 THEN INPUT #1, P: FOR I = 1 TO N - 1: P(I) = P: NEXT
20 IF M10 = 1 THEN FOR I = 1 TO N - 1: INPUT #1, P(I): NEXT I
21 IF M7 = 1 THEN FOR I = 1 TO N: INPUT #1, AF(I): NEXT I
22 IF M8 = 1 THEN FOR I = 1 TO N: INPUT #1, M(I): NEXT I
23 CLOSE: OPEN "O", #1, "pont.out"
24 PRINT #1, "IN THE NAME OF GOD"
25 PRINT #1, "ANALYSIS OF THE FLOATING STRUCTUR"
26 PRINT #1, S$(M0)
27 PRINT #1, "NUMBER OF JOINTS:"; N
28 PRINT #1, "NUMBER OF MEMBERS:"; N - 1
29 PRINT #1, "CONSTANT E"; EE; "ALL"
30 PRINT #1, "MEMBER PROPERTIES:"
31 IF M2 = 1 THEN 33
32 FOR J = 1 TO N - 1: PRINT #1, "I("; J; ")="; AI(J): NEXT J: GOTO 34
33 PRINT #1, "CONSTANT I"; AI(1); "ALL"
34 PRINT #1, "SPRING COEFICENT:"
35 IF M3 = 1 THEN 37
36 FOR J = 1 TO N - 1: PRINT #1, "K("; J; ")="; KK(J): NEXT J: GOTO 38
37 PRINT #1, "CONSTANT K"; KK(1); "ALL"
38 PRINT #1, "RIGID ROTATIONS:"
39 PRINT #1, "POSETIVE ROTATION:"; T1: PRINT #1, "NEGATIVE ROTATION:"; T2
40 PRINT #1, "CONSTANT MEMBERS LENGTH:"; L; "ALL"
41 PRINT #1, "LOADING CASES:"
42 IF M6 = 1 THEN PRINT #1, "MEMBERS LOADS:"
43 IF M9 = 1 THEN PRINT #1, "CONSTANT DISTRIBUTED P="; P(1); "ALL"
44 IF M10 <> 1 THEN 47
45 FOR J = 1 TO N - 1: IF P(J) <> 0 THEN PRINT #1, "P("; J; ")="; P(J)
46 NEXT J
47 IF M7 <> 1 THEN 50
48 PRINT #1, "JOINT LOADS:": FOR J = 1 TO N: IF AF(J) <> 0 THEN PRINT #1, "F("; J; ")="; AF(J)
49 NEXT J
50 IF M8 <> 1 THEN 53
51 PRINT #1, "JOINT MOMENTS:": FOR J = 1 TO N: IF M(J) <> 0 THEN PRINT #1, "M("; J; ")="; M(J)
52 NEXT J
53 REM
54 REM BEGINNING THE PROGRAM
55 IF M0 = 3 THEN GOSUB 453: R = 1: S = 1: R(S) = 1: GOTO 86
56 LL = L: LP = L: IF M0 = 1 THEN LL = L / 2
57 F(1) = AF(1): F(2) = M(1): O = 0
58 FOR I = 1 TO N - 1: J1 = 2 * I - 1: EI(I) = EE * AI(I): J(I) = 0
59 GOSUB 223
60 NEXT I: IF M0 = 1 THEN J(N) = 1: SS = N: L = LL: GOSUB 319: L = LP
61 S = 0: R = 0
62 S = S + 1: PRINT : PRINT : PRINT "BEGINNING THE CYCLE("; S; ")"
63 GOSUB 109
64 FOR I = 1 TO N - 1: IF I = N - 1 THEN L = LL
65 IF J(I) <> 0 THEN 69
66 IF J(I + 1) = 0 THEN GOSUB 234
67 IF J(I + 1) <> 0 THEN GOSUB 248
68 GOTO 71
69 IF J(I + 1) = 0 THEN GOSUB 265
70 IF J(I + 1) <> 0 THEN GOSUB 281
71 T1(I) = 0: M1(I) = 0: T2(I) = 0: M2(I) = 0
72 FOR J = 1 TO 4: IXJ = 2 * I - 2 + J
73 T1(I) = T1(I) + KB(1, J) * FA(IXJ)
74 M1(I) = M1(I) + KB(2, J) * FA(IXJ)
75 T2(I) = T2(I) - KB(3, J) * FA(IXJ)
76 M2(I) = M2(I) - KB(4, J) * FA(IXJ)
77 NEXT J
78 IF J(I) <> 0 THEN 82
79 IF J(I + 1) = 0 THEN GOSUB 295
80 IF J(I + 1) <> 0 THEN GOSUB 300
81 GOTO 84
82 IF J(I + 1) = 0 THEN GOSUB 306
83 IF J(I + 1) <> 0 THEN GOSUB 312
84 NEXT I: L = LP
85 GOSUB 171: FOR I = 1 TO N: PRINT I, J$(J(I) + 1): NEXT I
86 PRINT "R="; R: FOR I = 1 TO N - 1: Y(I) = Y(I) + FA(2 * I - 1) * R(S)
87 RT(I) = RT(I) + FA(2 * I) * R(S)
88 TL(I) = TL(I) + T1(I) * R(S)
89 ML(I) = ML(I) + M1(I) * R(S)
90 TR(I) = TR(I) + T2(I) * R(S)
91 MR(I) = MR(I) + M2(I) * R(S)
92 NEXT I
93 Y(N) = Y(N) + FA(2 * N - 1) * R(S)
94 RT(N) = RT(N) + FA(2 * N) * R(S)
95 GOSUB 96: IF R >= 1 THEN : END ELSE GOTO 62
96 REM SUBROUTINE NO.1
97 PRINT #1, "CYCLE LOADS;": R(S) = R(S) + R(S - 1)
98 PRINT #1, "R("; S; ")="; R(S)
99 PRINT #1, " ": PRINT #1, "  DISPLACEMENTS OF ALL JOINTS:"
100 PRINT #1, "  JNT  DEFL.Y    ROTN.Z    COND."
101 FOR I = 1 TO N: PRINT #1, USING "#####"; I; : PRINT #1, USING "#####.#####"; Y(I); RT(I); : PRINT #1, "    "; J$(J(I) + 1): NEXT I
102 PRINT #1, " ": PRINT #1, " FORCES AT END OF MEMBERS"
103 PRINT #1, " MBR JNT  SHEAR.Y    MOMENT.Z"
104 FOR I = 1 TO N - 1
105 PRINT #1, USING "#####"; I; : PRINT #1, USING "#####.#####"; TL(I); : PRINT #1, USING "#####.#####"; ML(I)
106 PRINT #1, USING "#####"; I + 1; : PRINT #1, USING "#####.#####"; TR(I); : PRINT #1, USING "#####.#####"; MR(I)
107 NEXT: PRINT #1, "*****"
108 RETURN
109 REM SUBROUTINE NO.2
110 FOR I = 1 TO 2 * N - 1 STEP 2: FOR J = 1 TO 4: KA(I, J) = K(I, J)
111 IF J(I / 2 + .5) = 0 THEN KA(I + 1, J) = 0 ELSE KA(I + 1, J) = K(I + 1, J)
112 NEXT J: FA(I) = F(I): IF J(I / 2 + .5) = 0 THEN FA(I + 1) = 0 ELSE FA(I + 1) = F(I + 1)
113 NEXT I
114 A = KA(1, 4): PRINT "Reducing joint 1"
115 IF A <= 0 THEN 146
116 KA(1, 4) = SQR(A)
117 FOR I = 2 TO 4: Z = 5 - I
118 KA(I, Z) = KA(I, Z) / KA(1, 4)
119 NEXT I
120 FOR J = 2 TO 2 * N - 1: IF J - INT(J / 2) * 2 = 1 THEN PRINT "Reducing joint"; INT(J / 2 + .5)
121 IF KA(J, 4) = 0 THEN 144
122 X = 0: IF J > 4 THEN 127
123 FOR IXJ = 1 TO J - 1: Z = 4 - J + IXJ
124 X = X + KA(J, Z) * KA(J, Z)
125 NEXT IXJ
126 GOTO 130
127 FOR IXJ = J - 3 TO J - 1: Z = 4 - J + IXJ
128 X = X + KA(J, Z) * KA(J, Z)
129 NEXT IXJ
130 A = KA(J, 4) - X
131 IF A <= 0 THEN 146
132 KA(J, 4) = SQR(A)
133 IF J = 2 * N THEN 144
134 FOR I1 = J + 1 TO 2 * N: X = 0: IF I1 > 4 THEN 138
135 FOR IXJ = 1 TO J - 1: X = X + KA(I1, 4 - I1 + IXJ) * KA(J, 4 - J + IXJ)
136 NEXT IXJ
137 GOTO 141
138 IF I1 - 2 - J > 0 THEN 141
139 FOR IXJ = I1 - 3 TO J - 1: X = X + KA(I1, 4 - I1 + IXJ) * KA(J, 4 - J + IXJ)
140 NEXT IXJ
141 IF J + 4 - I1 <= 0 THEN 143
142 KA(I1, 4 - I1 + J) = (KA(I1, 4 - I1 + J) - X) / KA(J, 4)
143 NEXT I1
144 NEXT J
145 GOTO 148
146 PRINT "MATRIX OF COFFICIENTS IS NOT POSITIVE DEFINITE"
147 PRINT "END": END
148 N = 2 * N
149 FA(1) = FA(1) / KA(1, 4): PRINT
150 FOR I1 = 2 TO N: X = 0: IF KA(I1, 4) = 0 THEN 158 ELSE : IF I1 - 2 * INT(I1 / 2) = 1 THEN : PRINT "Forward sweep joint"; INT(I1 / 2 + .5)
151 IF I1 > 4 THEN 155
152 FOR IXJ = 1 TO I1 - 1: X = X + KA(I1, 4 - I1 + IXJ) * FA(IXJ)
153 NEXT IXJ
154 GOTO 157
155 FOR IXJ = I1 - 3 TO I1 - 1: X = X + KA(I1, 4 - I1 + IXJ) * FA(IXJ)
156 NEXT IXJ
157 FA(I1) = (FA(I1) - X) / KA(I1, 4)
158 NEXT I1: PRINT
159 IF KA(N, 4) <> 0 THEN FA(N) = FA(N) / KA(N, 4)
160 FOR I1 = 1 TO N - 1: X = 0: IF KA(N - I1, 4) = 0 THEN 168 ELSE IF I1 - 2 * INT(I1 / 2) = 1 THEN PRINT "Backward sweep joint"; INT(I1 / 2 + .5)
161 IF 3 - I1 <= 0 THEN 165
162 FOR IXJ = N + 1 - I1 TO N: X = X + KA(IXJ, N - IXJ - I1 + 4) * FA(IXJ)
163 NEXT IXJ
164 GOTO 167
165 FOR IXJ = N - I1 + 1 TO N - I1 + 3: X = X + KA(IXJ, N - IXJ - I1 + 4) * FA(IXJ)
166 NEXT IXJ
167 FA(N - I1) = (FA(N - I1) - X) / KA(N - I1, 4)
168 NEXT I1
169 N = N / 2
170 RETURN
171 REM SUBROUTINE NO.3
172 REM FINDING THE MINIMUM FORCEFOR CYCLE(S)
173 IF M0 = 1 AND N = 3 THEN L2 = L / 2 ELSE L2 = L
174 XJ = 10 ^ 6: YJ = 10 ^ 6
175 FOR I = 2 TO N - 1: IF I = N - 1 THEN L2 = LL
176 TT(I) = (FA(2 * I - 1) - FA(2 * I + 1)) / L2 - (FA(2 * I - 3) - FA(2 * I - 1)) / L
177 P1 = (T1 - T(I)) / TT(I)
178 IF P1 <= .000001 OR P1 > XJ THEN 180
179 XJ = P1: S1 = I
180 P2 = (T2 - T(I)) / TT(I)
181 IF P2 > YJ OR P2 <= .000001 THEN 183
182 YJ = P2: S2 = I
183 NEXT I: CLS
184 IF YJ < XJ THEN 191
185 R(S) = XJ: SS = S1
186 IF J(SS) = 0 THEN 189
187 J(SS) = 0: O = 0: PRINT "JOINT"; SS; "IS POSITIVE OPENED"
188 GOTO 196
189 J(SS) = 1: O = 1: PRINT "JOINT"; SS; "IS LOCKED IN POSITIVE ROTATION"
190 GOTO 196
191 IF J(S2) = 0 THEN 194
192 J(S2) = 0: O = 0: PRINT "JOINT"; S2; "IS NEGATIVE OPENED"
193 GOTO 195
194 J(S2) = -1: O = 1: PRINT "JOINT"; S2; "IS LOCKED IN NEGATIVE ROTATION"
195 R(S) = YJ: SS = S2
196 SSX = SS: GOSUB 211: R = R + R(S): IF R > 1 THEN R(S) = R(S) - (R - 1)
197 FOR I = 2 TO N - 1: T(I) = T(I) + R(S) * TT(I): IF SSX = I THEN 207
198 RR = .000001: IF J(I) = 0 THEN RR = .00001
199 IF ABS(T(I) / T2 - 1) >= RR THEN 203
200 T(I) = T2
201 SS = I: IF J(I) = 0 THEN J(I) = -1: O = 1: PRINT "JOINT"; SS; "IS LOCKED IN NEGATIVE ROTATION" ELSE J(I) = 0: O = 0: PRINT "JOINT"; SS; " IS NEGATIVE OPENED"
202 GOSUB 211
203 IF ABS(T(I) / T1 - 1) >= RR THEN 207
204 T(I) = T1
205 SS = I: IF J(I) = 0 THEN J(I) = 1: O = 1: PRINT "JOINT"; SS; "IS LOCKED IN POSITIVE ROTATION" ELSE J(I) = 0: O = 0: PRINT "JOINT"; SS; " IS POSITIVE OPENED"
206 GOSUB 211
207 NEXT I
208 PRINT "R("; S; ")="; R(S)
209 IF R = 1 THEN RETURN 56
210 RETURN
211 REM SUBROUTINE NO.4
212 IF O = 0 THEN 218
213 IF J(SS - 1) = 0 THEN GOSUB 319
214 IF J(SS - 1) <> 0 THEN GOSUB 333
215 IF J(SS + 1) = 0 THEN GOSUB 352
216 IF J(SS + 1) <> 0 THEN GOSUB 366
217 RETURN
218 IF J(SS - 1) = 0 THEN GOSUB 425
219 IF J(SS - 1) <> 0 THEN GOSUB 386
220 IF J(SS + 1) = 0 THEN GOSUB 439
221 IF J(SS + 1) <> 0 THEN GOSUB 405
222 RETURN
223 REM SUBROUTINE NO.5
224 REM ASSEMBLY FORCES & STIFFNESS MATRIX FOR TWO PINED SUPPORT BEAM
225 IF I = N - 1 THEN L = LL
226 F(J1) = F(J1) + P(I) * L / 2
227 F(J1 + 2) = F(J1 + 2) + P(I) * L / 2 + AF(I + 1)
228 F(J1 + 3) = F(J1 + 3) + M(I + 1)
229 K(J1, 4) = K(J1, 4) + KK(I) * L / 3
230 K(J1 + 2, 2) = K(J1 + 2, 2) + KK(I) * L / 6
231 K(J1 + 2, 4) = K(J1 + 2, 4) + KK(I) * L / 3
232 IF I = N - 1 THEN L = LP
233 RETURN
234 REM SUBROUTINE NO.6
235 REM STIFFNESS MATRIX FOR TWO PINNED SUPPORT BEAM ELEMENT
236 '      0-----0
237 KB(1, 1) = KK(I) * L / 3
238 KB(1, 2) = 0
239 KB(1, 3) = KK(I) * L / 6
240 KB(1, 4) = 0
241 KB(2, 1) = KB(1, 2)
242 KB(2, 2) = 0
243 KB(2, 3) = 0
244 KB(2, 4) = 0
245 KB(3, 1) = KB(1, 3): KB(3, 2) = KB(2, 3): KB(3, 3) = KB(1, 1): KB(3, 4) = KB(1, 2)
246 KB(4, 1) = KB(1, 4): KB(4, 2) = KB(2, 4): KB(4, 3) = KB(3, 4): KB(4, 4) = KB(2, 2)
247 RETURN
248 REM SUBROUTINE NO.7
249 REM STIFFNESS MATRIX FOR PINNED-FIXED SUPPORT BEAM ELEMENT
250 '      0-----1
251 KB(1, 1) = 3 * EI(I) / L ^ 3 + 33 * KK(I) * L / 140
252 KB(1, 2) = 0
253 KB(1, 3) = -3 * EI(I) / L ^ 3 + 39 * KK(I) * L / 280
254 KB(1, 4) = 3 * EI(I) / L ^ 2 - 11 * KK(I) * L ^ 2 / 280
255 KB(2, 1) = KB(1, 2)
256 KB(2, 2) = 0
257 KB(2, 3) = 0
258 KB(2, 4) = 0
259 KB(3, 1) = KB(1, 3): KB(3, 2) = KB(2, 3)
260 KB(3, 3) = 3 * EI(I) / L ^ 3 + 17 * KK(I) * L / 35
261 KB(3, 4) = -3 * EI(I) / L ^ 2 - 3 * KK(I) * L ^ 2 / 35
262 KB(4, 1) = KB(1, 4): KB(4, 2) = KB(2, 4): KB(4, 3) = KB(3, 4)
263 KB(4, 4) = 3 * EI(I) / L + 2 * KK(I) * L ^ 3 / 105
264 RETURN
265 REM SUBROUTINE NO.8
266 REM STIFFNESS MATRIX FOR FIXED-PINNED SUPPORT BEAM ELEMENT
267 '      1-----0
268 KB(1, 1) = 3 * EI(I) / L ^ 3 + 17 * KK(I) * L / 35
269 KB(1, 2) = 3 * EI(I) / L ^ 2 + 3 * KK(I) * L ^ 2 / 35
270 KB(1, 3) = -3 * EI(I) / L ^ 3 + 39 * KK(I) * L / 280
271 KB(1, 4) = 0
272 KB(2, 1) = KB(1, 2)
273 KB(2, 2) = 3 * EI(I) / L + 2 * KK(I) * L ^ 3 / 105
274 KB(2, 3) = -3 * EI(I) / L ^ 2 + 11 * KK(I) * L ^ 2 / 280
275 KB(2, 4) = 0
276 KB(3, 1) = KB(1, 3): KB(3, 2) = KB(2, 3)
277 KB(3, 3) = 3 * EI(I) / L ^ 3 + 33 * KK(I) * L / 140
278 KB(3, 4) = 0
279 KB(4, 1) = KB(1, 4): KB(4, 2) = KB(2, 4): KB(4, 3) = KB(3, 4): KB(4, 4) = 0
280 RETURN
281 REM SUBROUTINE NO.9
282 REM STIFFNESS MATRIX FOR TWO FIXED SUPPORT BEAM ELEMENT
283 '      1-----1
284 KB(1, 1) = 12 * EI(I) / L ^ 3 + 13 * KK(I) * L / 35
285 KB(1, 2) = 6 * EI(I) / L ^ 2 + 11 * KK(I) * L ^ 2 / 210
286 KB(1, 3) = -12 * EI(I) / L ^ 3 + 9 * KK(I) * L / 70
287 KB(1, 4) = 6 * EI(I) / L ^ 2 - 13 * KK(I) * L ^ 2 / 420
288 KB(2, 1) = KB(1, 2)
289 KB(2, 2) = 4 * EI(I) / L + KK(I) * L ^ 3 / 105
290 KB(2, 3) = -KB(1, 4)
291 KB(2, 4) = 2 * EI(I) / L - KK(I) * L ^ 3 / 140
292 KB(3, 1) = KB(1, 3): KB(3, 2) = KB(2, 3): KB(3, 3) = KB(1, 1): KB(3, 4) = -KB(1, 2)
293 KB(4, 1) = KB(1, 4): KB(4, 2) = KB(2, 4): KB(4, 3) = KB(3, 4): KB(4, 4) = KB(2, 2)
294 RETURN
295 REM SUBROUTINE NO.10
296 REM SHEARS FOR TWO PINNED SUPPORT BEAM ELEMENT
297 T1(I) = T1(I) - P(I) * L / 2
298 T2(I) = T2(I) + P(I) * L / 2
299 RETURN
300 REM SUBROUTINE NO.11
301 REM SHEARS & MONENT FOR PINNED-FIXED SUPPORT BEAM ELEMENT
302 T1(I) = T1(I) - 3 * P(I) * L / 8
303 T2(I) = T2(I) + 5 * P(I) * L / 8
304 M2(I) = M2(I) - P(I) * L ^ 2 / 8
305 RETURN
306 REM SUBROUTINE NO.12
307 REM SHEARS & MONENT FOR FIXED-PINNED SUPPORT BEAM ELEMENT
308 T1(I) = T1(I) - 5 * P(I) * L / 8
309 T2(I) = T2(I) + 3 * P(I) * L / 8
310 M1(I) = M1(I) - P(I) * L ^ 2 / 8
311 RETURN
312 REM SUBROUTINE NO.13
313 REM SHEARS & MONENT FOR FIXED-FIXED SUPPORT BEAM ELEMENT
314 T1(I) = T1(I) - P(I) * L / 2
315 T2(I) = T2(I) + P(I) * L / 2
316 M1(I) = M1(I) - P(I) * L ^ 2 / 12
317 M2(I) = M2(I) - P(I) * L ^ 2 / 12
318 RETURN
319 REM SUBROUTINE NO.14
320 REM ADDING STIFNESS & FORCE MATRIX OF PINNED-FIXED ELEMENT TO TWO PINNED ELEMENT
321 '      0-----0 ----> 0-----1
322 J1 = 2 * SS - 3: I = SS - 1
323 F(J1) = F(J1) - P(I) * L / (8)
324 F(J1 + 2) = F(J1 + 2) + P(I) * L / (8)
325 F(J1 + 3) = F(J1 + 3) - P(I) * L ^ 2 / (8)
326 K(J1, 4) = K(J1, 4) + 3 * EI(I) / L ^ 3 - .0976 * KK(I) * L
327 K(J1 + 2, 2) = K(J1 + 2, 2) - 3 * EI(I) / L ^ 3 - .0274 * KK(I) * L
328 K(J1 + 3, 1) = K(J1 + 3, 1) + 3 * EI(I) / L ^ 2 - 11 * KK(I) * L ^ 2 / 280
329 K(J1 + 2, 4) = K(J1 + 2, 4) + 3 * EI(I) / L ^ 3 + .01524 * KK(I) * L
330 K(J1 + 3, 3) = K(J1 + 3, 3) - 3 * EI(I) / L ^ 2 - 3 * KK(I) * L ^ 2 / 35
331 K(J1 + 3, 4) = K(J1 + 3, 4) + 3 * EI(I) / L + 2 * KK(I) * L ^ 3 / 105
332 RETURN
333 REM SUBROUTINE NO.15
334 REM ADDING STIFNESS & FORCE MATRIX OF TWO FIXED ELEMENT TO TWO FIXED-PINNED ELEMENT
335 '      1-----0 ----> 1-----1
336 J1 = 2 * SS - 3: I = SS - 1
337 F(J1) = F(J1) - P(I) * L / 8
338 F(J1 + 1) = F(J1 + 1) - P(I) * L ^ 2 / 24
339 F(J1 + 2) = F(J1 + 2) + P(I) * L / 8
340 F(J1 + 3) = F(J1 + 3) - P(I) * L ^ 2 / 12
341 K(J1, 4) = K(J1, 4) + 9 * EI(I) / L ^ 3 - .1143 * KK(I) * L
342 K(J1 + 1, 3) = K(J1 + 1, 3) + 3 * EI(I) / L ^ 2 - .0333 * KK(I) * L ^ 2
343 K(J1 + 2, 2) = K(J1 + 2, 2) - 9 * EI(I) / L ^ 3 - .0107 * KK(I) * L
344 K(J1 + 3, 1) = K(J1 + 3, 1) + 6 * EI(I) / L ^ 2 - 13 * KK(I) * L ^ 2 / 420
345 K(J1 + 1, 4) = K(J1 + 1, 4) + EI(I) / L - KK(I) * L ^ 3 / 105
346 K(J1 + 2, 3) = K(J1 + 2, 3) - 3 * EI(I) / L ^ 2 - .0083 * KK(I) * L ^ 2
347 K(J1 + 3, 2) = K(J1 + 3, 2) + 2 * EI(I) / L - KK(I) * L ^ 3 / 140
348 K(J1 + 2, 4) = K(J1 + 2, 4) + 9 * EI(I) / L ^ 3 + .1357 * KK(I) * L
349 K(J1 + 3, 3) = K(J1 + 3, 3) - 6 * EI(I) / L ^ 2 - 11 * KK(I) * L ^ 2 / 210
350 K(J1 + 3, 4) = K(J1 + 3, 4) + 4 * EI(I) / L + KK(I) * L ^ 3 / 105
351 RETURN
352 REM SUBROUTINE NO.16
353 REM ADDING STIFNESS & FORCE MATRIX OF FIXED-PINNED ELEMENT TO TWO PINNED ELEMENT
354 '      0-----0 ----> 1-----0
355 J1 = 2 * SS - 1: I = SS
356 F(J1) = F(J1) + P(I) * L / 8
357 F(J1 + 1) = F(J1 + 1) + P(I) * L ^ 2 / 8
358 F(J1 + 2) = F(J1 + 2) - P(I) * L / 8
359 K(J1, 4) = K(J1, 4) + 3 * EI(I) / L ^ 3 + .1524 * KK(I) * L
360 K(J1 + 1, 3) = K(J1 + 1, 3) + 3 * EI(I) / L ^ 2 + 3 * KK(I) * L ^ 2 / 35
361 K(J1 + 2, 2) = K(J1 + 2, 2) - 3 * EI(I) / L ^ 3 - .0274 * KK(I) * L
362 K(J1 + 1, 4) = K(J1 + 1, 4) + 3 * EI(I) / L + 2 * KK(I) * L ^ 3 / 105
363 K(J1 + 2, 3) = K(J1 + 2, 3) - 3 * EI(I) / L ^ 2 + 11 * KK(I) * L ^ 2 / 280
364 K(J1 + 2, 4) = K(J1 + 2, 4) + 3 * EI(I) / L ^ 3 - .0976 * KK(I) * L
365 RETURN
366 REM SUBROUTINE NO.17
367 REM ADDING STIFNESS & FORCE MATRIX OF TWO FIXED ELEMENT TO TWO PINNED-FIXED ELEMENT
368 '      0-----1 ----> 1-----1
369 J1 = 2 * SS - 1: I = SS: IF I = N - 1 THEN L = LL
370 F(J1) = F(J1) + P(I) * L / 8
371 F(J1 + 1) = F(J1 + 1) + P(I) * L ^ 2 / 12
372 F(J1 + 2) = F(J1 + 2) - P(I) * L / 8
373 F(J1 + 3) = F(J1 + 3) + P(I) * L ^ 2 / 24
374 K(J1, 4) = K(J1, 4) + 9 * EI(I) / L ^ 3 + .1357 * KK(I) * L
375 K(J1 + 1, 3) = K(J1 + 1, 3) + 6 * EI(I) / L ^ 2 + 11 * KK(I) * L ^ 2 / 210
376 K(J1 + 2, 2) = K(J1 + 2, 2) - 9 * EI(I) / L ^ 3 - .0107 * KK(I) * L
377 K(J1 + 3, 1) = K(J1 + 3, 1) + 3 * EI(I) / L ^ 2 - .081 * KK(I) * L ^ 2
378 K(J1 + 1, 4) = K(J1 + 1, 4) + 4 * EI(I) / L + KK(I) * L ^ 3 / 105
379 K(J1 + 2, 3) = K(J1 + 2, 3) - 6 * EI(I) / L ^ 2 + 13 * KK(I) * L ^ 2 / 420
380 K(J1 + 3, 2) = K(J1 + 3, 2) + 2 * EI(I) / L - KK(I) * L ^ 3 / 140
381 K(J1 + 2, 4) = K(J1 + 2, 4) + 9 * EI(I) / L ^ 3 - .1143 * KK(I) * L
382 K(J1 + 3, 3) = K(J1 + 3, 3) - 3 * EI(I) / L ^ 2 - .03333 * KK(I) * L ^ 2
383 K(J1 + 3, 4) = K(J1 + 3, 4) + EI(I) / L - KK(I) * L ^ 3 / 105
384 IF I = N - 1 THEN L = LP
385 RETURN
386 REM SUBROUTINE NO.18
387 REM MINUS STIFNESS & FORCE MATRIX OF FIXED-PINNED ELEMENT ON TWO FIXED ELEMENT
388 '      1-----1 ----> 1-----0
389 J1 = 2 * SS - 3: I = SS - 1
390 F(J1) = F(J1) + P(I) * L / 8
391 F(J1 + 1) = F(J1 + 1) + P(I) * L ^ 2 / 24
392 F(J1 + 2) = F(J1 + 2) - P(I) * L / 8
393 F(J1 + 3) = F(J1 + 3) + P(I) * L ^ 2 / 12
394 K(J1, 4) = K(J1, 4) - 9 * EI(I) / L ^ 3 + .1143 * KK(I) * L
395 K(J1 + 1, 3) = K(J1 + 1, 3) - 3 * EI(I) / L ^ 2 + .0333 * KK(I) * L ^ 2
396 K(J1 + 2, 2) = K(J1 + 2, 2) + 9 * EI(I) / L ^ 3 + .0107 * KK(I) * L
397 K(J1 + 3, 1) = K(J1 + 3, 1) - 6 * EI(I) / L ^ 2 + 13 * KK(I) * L ^ 2 / 420
398 K(J1 + 1, 4) = K(J1 + 1, 4) - EI(I) / L + KK(I) * L ^ 3 / 105
399 K(J1 + 2, 3) = K(J1 + 2, 3) + 3 * EI(I) / L ^ 2 + .0083 * KK(I) * L ^ 2
400 K(J1 + 3, 2) = K(J1 + 3, 2) - 2 * EI(I) / L + KK(I) * L ^ 3 / 140
401 K(J1 + 2, 4) = K(J1 + 2, 4) - 9 * EI(I) / L ^ 3 - .1357 * KK(I) * L
402 K(J1 + 3, 3) = K(J1 + 3, 3) + 6 * EI(I) / L ^ 2 + 11 * KK(I) * L ^ 2 / 210
403 K(J1 + 3, 4) = K(J1 + 3, 4) - 4 * EI(I) / L - KK(I) * L ^ 3 / 105
404 RETURN
405 REM SUBROUTINE NO.19
406 REM MINUS STIFNESS & FORCE MATRIX OF PINNED-FIXED ELEMENT ON TWO FIXED ELEMENT
407 '      1-----1 -----> 0-----1
408 J1 = 2 * SS - 1: I = SS: IF I = N - 1 THEN L = LL
409 F(J1) = F(J1) - P(I) * L / 8
410 F(J1 + 1) = F(J1 + 1) - P(I) * L ^ 2 / 12
411 F(J1 + 2) = F(J1 + 2) + P(I) * L / 8
412 F(J1 + 3) = F(J1 + 3) - P(I) * L ^ 2 / 24
413 K(J1, 4) = K(J1, 4) - 9 * EI(I) / L ^ 3 - .1357 * KK(I) * L
414 K(J1 + 1, 3) = K(J1 + 1, 3) - 6 * EI(I) / L ^ 2 - 11 * KK(I) * L ^ 2 / 210
415 K(J1 + 2, 2) = K(J1 + 2, 2) + 9 * EI(I) / L ^ 3 + .0107 * KK(I) * L
416 K(J1 + 3, 1) = K(J1 + 3, 1) - 3 * EI(I) / L ^ 2 + .081 * KK(I) * L ^ 2
417 K(J1 + 1, 4) = K(J1 + 1, 4) - 4 * EI(I) / L - KK(I) * L ^ 3 / 105
418 K(J1 + 2, 3) = K(J1 + 2, 3) + 6 * EI(I) / L ^ 2 - 13 * KK(I) * L ^ 2 / 420
419 K(J1 + 3, 2) = K(J1 + 3, 2) - 2 * EI(I) / L + KK(I) * L ^ 3 / 140
420 K(J1 + 2, 4) = K(J1 + 2, 4) - 9 * EI(I) / L ^ 3 + .1143 * KK(I) * L
421 K(J1 + 3, 3) = K(J1 + 3, 3) + 3 * EI(I) / L ^ 2 + .03333 * KK(I) * L ^ 2
422 K(J1 + 3, 4) = K(J1 + 3, 4) - EI(I) / L + KK(I) * L ^ 3 / 105
423 IF I = N - 1 THEN L = LP
424 RETURN
425 REM SUBROUTINE NO.20
426 REM MINUS STIFNESS & FORCE MATRIX OF TWO PINNED ELEMENT ON PINNED-FIXED ELEMENT
427 '      0-----1 -----> 0-----0
428 J1 = 2 * SS - 3: I = SS - 1
429 F(J1) = F(J1) + P(I) * L / 8
430 F(J1 + 2) = F(J1 + 2) - P(I) * L / 8
431 F(J1 + 3) = F(J1 + 3) + P(I) * L ^ 2 / 8
432 K(J1, 4) = K(J1, 4) - 3 * EI(I) / L ^ 3 + .0976 * KK(I) * L
433 K(J1 + 2, 2) = K(J1 + 2, 2) + 3 * EI(I) / L ^ 3 + .0274 * KK(I) * L
434 K(J1 + 3, 1) = K(J1 + 3, 1) - 3 * EI(I) / L ^ 2 + 11 * KK(I) * L ^ 2 / 280
435 K(J1 + 2, 4) = K(J1 + 2, 4) - 3 * EI(I) / L ^ 3 - .01524 * KK(I) * L
436 K(J1 + 3, 3) = K(J1 + 3, 3) + 3 * EI(I) / L ^ 2 + 3 * KK(I) * L ^ 2 / 35
437 K(J1 + 3, 4) = K(J1 + 3, 4) - 3 * EI(I) / L - 2 * KK(I) * L ^ 3 / 105
438 RETURN
439 REM SUBROUTINE NO.21
440 REM MINUS STIFNESS & FORCE MATRIX OF TWO PINNED ELEMENT ON:FIXED-PINNED ELEMENT
441 '      1-----0 ----> 0-----0
442 J1 = 2 * SS - 1: I = SS
443 F(J1) = F(J1) - P(I) * L / 8
444 F(J1 + 1) = F(J1 + 1) - P(I) * L ^ 2 / 8
445 F(J1 + 2) = F(J1 + 2) + P(I) * L / 8
446 K(J1, 4) = K(J1, 4) - 3 * EI(I) / L ^ 3 - .1524 * KK(I) * L
447 K(J1 + 1, 3) = K(J1 + 1, 3) - 3 * EI(I) / L ^ 2 - 3 * KK(I) * L ^ 2 / 35
448 K(J1 + 2, 2) = K(J1 + 2, 2) + 3 * EI(I) / L ^ 3 + .0274 * KK(I) * L
449 K(J1 + 1, 4) = K(J1 + 1, 4) - 3 * EI(I) / L - 2 * KK(I) * L ^ 3 / 105
450 K(J1 + 2, 3) = K(J1 + 2, 3) + 3 * EI(I) / L ^ 2 - 11 * KK(I) * L ^ 2 / 280
451 K(J1 + 2, 4) = K(J1 + 2, 4) - 3 * EI(I) / L ^ 3 + .0976 * KK(I) * L
452 RETURN
453 REM SUBROUTIN NO.22
454 REM BEAB ON ELASTIC FOUNDATION
455 '      1-----1
456 F(1) = AF(1): F(2) = M(1)
457 FOR I = 1 TO N - 1: J1 = 2 * I - 1: EI(I) = EE * AI(I): J(I) = 1
458 F(J1) = F(J1) + P(I) * L / 2
459 F(J1 + 1) = F(J1 + 1) + P(I) * L ^ 2 / 12
460 F(J1 + 2) = F(J1 + 2) + P(I) * L / 2 + AF(I + 1)
461 F(J1 + 3) = F(J1 + 3) - P(I) * L ^ 2 / 12 + M(I + 1)
462 K(J1, 4) = K(J1, 4) + 12 * EI(I) / L ^ 3 + 13 * KK(I) * L / 35
463 K(J1 + 1, 3) = K(J1 + 1, 3) + 6 * EI(I) / L ^ 2 + 11 * KK(I) * L ^ 2 / 210
464 K(J1 + 2, 2) = K(J1 + 2, 2) - 12 * EI(I) / L ^ 3 + 9 * KK(I) * L / 70
465 K(J1 + 3, 1) = K(J1 + 3, 1) + 6 * EI(I) / L ^ 2 - 13 * KK(I) * L ^ 2 / 420
466 K(J1 + 1, 4) = K(J1 + 1, 4) + 4 * EI(I) / L + KK(I) * L ^ 3 / 105
467 K(J1 + 2, 3) = K(J1 + 2, 3) - 6 * EI(I) / L ^ 2 + 13 * KK(I) * L ^ 2 / 420
468 K(J1 + 3, 2) = K(J1 + 3, 2) + 2 * EI(I) / L - KK(I) * L ^ 3 / 140
469 K(J1 + 2, 4) = K(J1 + 2, 4) + 12 * EI(I) / L ^ 3 + 13 * KK(I) * L / 35
470 K(J1 + 3, 3) = K(J1 + 3, 3) - 6 * EI(I) / L ^ 2 - 11 * KK(I) * L ^ 2 / 210
471 K(J1 + 3, 4) = K(J1 + 3, 4) + 4 * EI(I) / L + KK(I) * L ^ 3 / 105
472 IF I = 1 THEN GOSUB 409
473 IF I = N - 1 THEN GOSUB 390
474 NEXT I: J$(2) = "fix": J(1) = 0: J(N) = 0
475 GOSUB 109
476 FOR I = 1 TO N - 1: GOSUB 281
477 IF I = 1 THEN GOSUB 248
478 IF I = N - 1 THEN GOSUB 265
479 T1(I) = 0: M1(I) = 0: T2(I) = 0: M2(I) = 0
480 FOR J = 1 TO 4: IXJ = 2 * I - 2 + J
481 T1(I) = T1(I) + KB(1, J) * FA(IXJ)
482 M1(I) = M1(I) + KB(2, J) * FA(IXJ)
483 T2(I) = T2(I) - KB(3, J) * FA(IXJ)
484 M2(I) = M2(I) - KB(4, J) * FA(IXJ)
485 NEXT J
486 GOSUB 312
487 NEXT I
488 RETURN
