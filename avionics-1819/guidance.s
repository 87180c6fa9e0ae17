3*****
3
3 WPINTZ: THE REFERENCE TRAJECTORY'S PRECOMPUTATION (SECTION 4.1 (4)),
3 AVIONICS-FIXED/GUIDANCE.HPP (THE LAW LINE BY LINE), DOCS/GUIDANCE.MD. IN BANK
3 5 (THE REPORT'S 4D GUIDANCE, TABLE 3.1) FROM 05000, AFTER APPROACH.S: THE STL
3 CELLS IN BANK 1 THROUGH SR (SRBANK'1, ENTSR'011), THE WAYPOINT ARRAYS BY B
3 (B = I - 1 FOR WAYPOINT I), SR OFF FOR THE CONSTANTS, THE WORK WORDS, THE
3 CALLS AND THE RETURNS. A BANK-1 CALLER USES IRJP THROUGH A WORD CON'WPINTZ
3 (STLEXC DOES NOT CALL IT: 2.2 MS A WAYPOINT, DOCS/GUIDANCE.MD); SQRT (BANK 1,
3 NAVIGATION.S: THE FIXED FORM'S SQUARE_ROOT) THROUGH WZSQP. EACH LEG'S ROOT
3 ONCE, IN THE COURSES' LOOP (WZLA, WZXA, WZYA), NOT IN EVERY TURN.
3 IN OPERATE (IMODE .GT. 0) WHILE IWPVAL IS CLEAR: IWPVAL SET, THE SPEEDS
3 LIMITED, THE COURSES BY ATAN2, THEN PER WAYPOINT THE TURN (WZTRN), THE
3 ALONG-PATH DISTANCE, THE FLIGHT-PATH ANGLE (WZPTH) AND THE SCHEDULE.
3
         BANK'5
         ORG'05000
         ROUTINE
WPINTZ   0'0                REFERENCE TRAJECTORY PRECOMPUTATION
         SRBANK'1
         ENTSR'011
         ENTAL'MODE         I.C. (IMODE .LE. 0): SET UP, NOT YET FLOWN
         JPALNG'WZOUT
         JPALZ'WZOUT
         ENTAL'WPVAL        ONCE, AT THE START OF OPERATE
         JPALNZ'WZOUT
         ENTALK'-1
         STRAL'WPVAL
         STRZ'WPERR
         ENTAL'NWP          N = MIN(INWP, 30)
         SRBANK'P
         ENTSR'0
         CMAL'WZ30
         JPALNG'LOK+2
         ENTAL'WZ30
         STRAL'WZN
         ADDALK'-2
         JPALNG'WZOUT       FEWER THAN 2: NOTHING TO COMPUTE
         ENTB'WZN           THE SPEEDS WITHIN IWPVMN..IWPVMX, B = N-1 TO 0
         ENTBKB'-1
         SRBANK'1
         ENTSR'011
WZLIM    ENTALB'WPVI
         CMALB'WPVMN
         JPALP'LOK+3
         ENTALB'WPVMN
         STRALB'WPVI
         ENTALB'WPVMX       0: NO UPPER LIMIT
         JPALZ'WZLIM2
         CMALB'WPVI
         JPALP'WZLIM2
         STRALB'WPVI
WZLIM2   BJP'WZLIM
         SRBANK'P
         ENTSR'0
         STRZ'WZK           THE COURSES OF THE LEGS 1 TO N-1, K = I-1
WZCL     ENTB'WZK           EACH LEG ONCE: ITS LENGTH AND UNIT VECTOR KEPT
         RJP'WZLEG
         ENTB'WZK
         ENTAL'WZLL
         STRALB'WZLA
         ENTAL'WZUX
         STRALB'WZXA
         ENTAL'WZUY
         STRALB'WZYA
         ENTAL'WZDX
         JPALNZ'WZCL1
         ENTAL'WZDY
         JPALNZ'WZCL1
         ENTAL'WZK          A WAYPOINT WHERE THE ONE BEFORE IT IS: A FAULT
         ADDALK'2
         RJP'WZFLT
WZCL1    RJP'WZCRS
         ENTB'WZK
         SRBANK'1
         ENTSR'011
         STRALB'WPCI
         SRBANK'P
         ENTSR'0
         ENTAL'WZK
         ADDALK'1
         STRAL'WZK
         ADDALK'1
         CMAL'WZN
         JPALNG'WZCL
         ENTB'WZN           THE LAST KEEPS THE ONE BEFORE
         ENTBKB'-1
         SRBANK'1
         ENTSR'011
         ENTALB'WPCI-1
         STRALB'WPCI
         STRZ'WPLI          IWPLI(1) = 0
         SRBANK'P
         ENTSR'0
         ENTALK'1           THE FIRST WAYPOINT'S TURN (NONE)
         STRAL'WZI
         STRZ'WZK
         ENTB'WZK
         RJP'WZTRN
         STRAL'WZARC
WZML     ENTAL'WZARC        WAYPOINTS 2 TO N: I, K = I-1
         STRAL'WZPARC
         ENTAL'WZI
         STRAL'WZK
         ADDALK'1
         STRAL'WZI
         ENTB'WZK
         SRBANK'1
         ENTSR'011
         ENTALB'WPDI-1
         SRBANK'P
         ENTSR'0
         STRAL'WZPD
         RJP'WZTRN
         STRAL'WZARC
         ENTB'WZK           THE STRAIGHT PART OF THE LEG I-1 TO I
         ENTBKB'-1
         RJP'WZGET
         ENTB'WZK
         ENTAL'WZLL
         SUBAL'WZPD
         SRBANK'1
         ENTSR'011
         SUBALB'WPDI
         SRBANK'P
         ENTSR'0
         STRAL'WZST
         JPALP'WZM1
         ENTAL'WZI          BELOW 0: THE LEGS TOO SHORT FOR THE TURNS
         RJP'WZFLT
WZM1     ENTAL'WZPARC       RUN = STRAIGHT + (ARC(I-1) + ARC(I))/2
         ADDAL'WZARC
         RSHAL'1
         ADDAL'WZST
         STRAL'WZRUN
         ENTB'WZK
         SRBANK'1
         ENTSR'011
         ADDALB'WPLI-1
         STRALB'WPLI
         ENTALB'WPZI        RISE = IWPZI(I) - IWPZI(I-1)
         SUBALB'WPZI-1
         SRBANK'P
         ENTSR'0
         STRAL'WZRIS
         RJP'WZPTH
         ENTB'WZK
         SRBANK'1
         ENTSR'011
         STRALB'WPGI
         ENTALB'WPVI-1      THE SCHEDULE AT THE MEAN SPEED
         ADDALB'WPVI
         SRBANK'P
         ENTSR'0
         STRAL'WZSPD
         JPALNG'WZM2
         JPALNZ'WZM3
WZM2     ENTAL'WZI          NO SPEED: A FAULT, THE TIME HELD
         RJP'WZFLT
         ENTB'WZK
         SRBANK'1
         ENTSR'011
         ENTALB'WPTI-1
         STRALB'WPTI
         SRBANK'P
         ENTSR'0
         JP'WZM4
WZM3     ENTAL'WZRUN        RUN X 1185 / (V(I-1) + V(I)), 10 PER S
         MULAL'WZ1185
         DIVAL'WZSPD
         SRBANK'1
         ENTSR'011
         ADDALB'WPTI-1
         STRALB'WPTI
         SRBANK'P
         ENTSR'0
WZM4     ENTAL'WZI
         CMAL'WZN
         JPALNG'WZML
         SRBANK'1
         ENTSR'011
         ENTAL'WPGI+1       IWPGI(1) = IWPGI(2)
         STRAL'WPGI
         SRBANK'P
WZOUT    ENTSR'0
         IJP'WPINTZ
3*****
3
3 WZDIF: WZDX, WZDY = THE LEG FROM WAYPOINT B+1 TO B+2.
3
         ROUTINE
WZDIF    0'0                A LEG'S COMPONENTS
         SRBANK'1
         ENTSR'011
         ENTALB'WPXI+1
         SUBALB'WPXI
         SRBANK'P
         ENTSR'0
         STRAL'WZDX
         SRBANK'1
         ENTSR'011
         ENTALB'WPYI+1
         SUBALB'WPYI
         SRBANK'P
         ENTSR'0
         STRAL'WZDY
         IJP'WZDIF
3*****
3
3 WZLEG: THE LEG FROM WAYPOINT B+1: WZLL = SQRT(DX**2 + DY**2), WZUX, WZUY =
3 DX, DY X 2**15 / WZLL (2**15, 0 FOR A LEG OF NO LENGTH).
3
         ROUTINE
WZLEG    0'0                A LEG'S LENGTH AND UNIT VECTOR
         RJP'WZDIF
         ENTAL'WZDX
         MULAL'WZDX
         STRAL'WZSQ
         STRAU'WZSQ+1
         ENTAL'WZDY
         MULAL'WZDY
         ADDA'WZSQ
         IRJP'WZSQP
         STRAL'WZLL
         JPALNZ'WZLU
         ENTAL'WZ32K
         STRAL'WZUX
         STRZ'WZUY
         IJP'WZLEG
WZLU     ENTAL'WZDX
         MULAL'WZ32K
         DIVAL'WZLL
         STRAL'WZUX
         ENTAL'WZDY
         MULAL'WZ32K
         DIVAL'WZLL
         STRAL'WZUY
         IJP'WZLEG
3*****
3
3 WZGET: WZLL, WZUX, WZUY OF THE LEG FROM WAYPOINT B+1, AS THE COURSES' LOOP
3 KEPT THEM (WZLA, WZXA, WZYA): EACH ROOT ONCE, NOT IN EVERY TURN.
3
         ROUTINE
WZGET    0'0                A KEPT LEG
         ENTALB'WZLA
         STRAL'WZLL
         ENTALB'WZXA
         STRAL'WZUX
         ENTALB'WZYA
         STRAL'WZUY
         IJP'WZGET
3*****
3
3 WZOCT: AL = ATAN(AL) AT 360 PER DEG, AL ON 0..1 AT 2**16: THE ODD SERIES OF
3 ABRAMOWITZ AND STEGUN 4.4.47 IN S = X**2 BY HORNER, X 20626 / 2**16.
3
         ROUTINE
WZOCT    0'0                ARCTANGENT ON AN OCTANT
         STRAL'WZX
         MULAL'WZX
         RSHA'16
         STRAL'WZS
         ENTAL'WZA9
         MULAL'WZS
         RSHA'16
         ADDAL'WZA7
         MULAL'WZS
         RSHA'16
         ADDAL'WZA5
         MULAL'WZS
         RSHA'16
         ADDAL'WZA3
         MULAL'WZS
         RSHA'16
         ADDAL'WZA1
         MULAL'WZX
         RSHA'16
         MULAL'WZ20626
         RSHA'16
         IJP'WZOCT
3*****
3
3 WZCRS: AL = ATAN2(WZDY, WZDX) AT 360 PER DEG BY OCTANT, 0 FOR NO LEG.
3
         ROUTINE
WZCRS    0'0                A LEG'S COURSE
         ENTAL'WZDX
         JPALP'LOK+2
         CPAL
         STRAL'WZA
         ENTAL'WZDY
         JPALP'LOK+2
         CPAL
         STRAL'WZB
         ADDAL'WZA
         JPALNZ'WZC1
         ENTALK'0
         IJP'WZCRS
WZC1     ENTAL'WZA
         CMAL'WZB
         JPALNG'WZCLO
         ENTAL'WZB          ALONG X: ATAN(B/A)
         MULAL'WZ64K
         DIVAL'WZA
         RJP'WZOCT
         JP'WZC2
WZCLO    ENTAL'WZA          ALONG Y: 90 DEG - ATAN(A/B)
         MULAL'WZ64K
         DIVAL'WZB
         RJP'WZOCT
         CPAL
         ADDAL'WZ90
WZC2     STRAL'WZANG
         ENTAL'WZDX
         JPALP'WZC3
         ENTAL'WZANG        DX .LT. 0: 180 DEG - THE ANGLE
         CPAL
         ADDAL'WZ180
         STRAL'WZANG
WZC3     ENTAL'WZDY
         JPALP'WZC4
         ENTAL'WZANG        DY .LT. 0: NEGATIVE
         CPAL
         IJP'WZCRS
WZC4     ENTAL'WZANG
         IJP'WZCRS
3*****
3
3 WZHALF: AL TO +-180 DEG (360 PER DEG) BY ONE TURN.
3
         ROUTINE
WZHALF   0'0                TO A HALF TURN
         STRAL'WZH
         ENTAL'WZ180
         CMAL'WZH
         JPALNG'WZH1
         ENTAL'WZH
         ADDAL'WZ180
         JPALP'WZH2
         ENTAL'WZH          BELOW -180 DEG
         ADDAL'WZ360
         IJP'WZHALF
WZH1     ENTAL'WZH          ABOVE 180 DEG
         SUBAL'WZ360
         IJP'WZHALF
WZH2     ENTAL'WZH
         IJP'WZHALF
3*****
3
3 WZFLT: IWPERR = AL (A WAYPOINT) WHEN IWPERR IS 0: THE FIRST FAULT.
3
         ROUTINE
WZFLT    0'0                THE FIRST FAULT
         STRAL'WZE
         SRBANK'1
         ENTSR'011
         ENTAL'WPERR
         SRBANK'P
         ENTSR'0
         JPALNZ'WZF1
         ENTAL'WZE
         SRBANK'1
         ENTSR'011
         STRAL'WPERR
         SRBANK'P
         ENTSR'0
WZF1     IJP'WZFLT
3*****
3
3 WZTRN: THE TURN AT WAYPOINT WZI (B = WZI - 1) OF WZN: IWPDI, THE CENTRE
3 IWPXRI, IWPYRI; AL = THE ARC R |TURN| / 20626. AT THE ENDS, AND BEYOND 170
3 DEG (A FAULT), NO TURN: IWPDI 0, THE CENTRE THE WAYPOINT, AL 0. D = R |CROSS|
3 / (2**15 + DOT) OF THE LEGS' UNIT VECTORS: R TAN(|TURN|/2).
3
         ROUTINE
WZTRN    0'0                A TURN
         SRBANK'1
         ENTSR'011
         STRZB'WPDI
         ENTALB'WPXI
         STRALB'WPXRI
         ENTALB'WPYI
         STRALB'WPYRI
         SRBANK'P
         ENTSR'0
         ENTAL'WZI
         ADDALK'-1
         JPALZ'WZT0         THE FIRST
         ENTAL'WZI
         CMAL'WZN
         JPALZ'WZT0         THE LAST
         SRBANK'1
         ENTSR'011
         ENTALB'WPCI
         SUBALB'WPCI-1
         SRBANK'P
         ENTSR'0
         RJP'WZHALF
         STRAL'WZDEL
         JPALP'LOK+2
         CPAL
         STRAL'WZADL
         ENTAL'WZ170
         CMAL'WZADL
         JPALNG'WZTF        BEYOND 170 DEG: A REVERSAL
         ENTBKB'-1          THE LEG ARRIVING
         RJP'WZGET
         ENTAL'WZUX
         STRAL'WZIX
         ENTAL'WZUY
         STRAL'WZIY
         ENTBKB'1           THE LEG LEAVING
         RJP'WZGET
         ENTAL'WZIX         CROSS = UX(IN) UY(OUT) - UY(IN) UX(OUT)
         MULAL'WZUY
         STRAL'WZQ
         STRAU'WZQ+1
         ENTAL'WZIY
         MULAL'WZUX
         STRAL'WZQ2
         STRAU'WZQ2+1
         ENTAL'WZQ
         ENTAU'WZQ+1
         SUBA'WZQ2
         RSHA'15
         JPALP'LOK+2
         CPAL
         STRAL'WZCR
         ENTAL'WZIX         DOT = UX(IN) UX(OUT) + UY(IN) UY(OUT)
         MULAL'WZUX
         STRAL'WZQ
         STRAU'WZQ+1
         ENTAL'WZIY
         MULAL'WZUY
         ADDA'WZQ
         RSHA'15
         ADDAL'WZ32K
         STRAL'WZDEN
         SRBANK'1
         ENTSR'011
         ENTALB'WPRI
         SRBANK'P
         ENTSR'0
         STRAL'WZR
         MULAL'WZCR
         DIVAL'WZDEN
         SRBANK'1
         ENTSR'011
         STRALB'WPDI
         SRBANK'P
         ENTSR'0
         STRAL'WZD
         MULAL'WZIX         THE TANGENT POINT: WP - D U(IN)
         RSHA'15
         STRAL'WZT1
         SRBANK'1
         ENTSR'011
         ENTALB'WPXI
         SRBANK'P
         ENTSR'0
         SUBAL'WZT1
         STRAL'WZCX
         ENTAL'WZD
         MULAL'WZIY
         RSHA'15
         STRAL'WZT1
         SRBANK'1
         ENTSR'011
         ENTALB'WPYI
         SRBANK'P
         ENTSR'0
         SUBAL'WZT1
         STRAL'WZCY
         ENTAL'WZR          THE CENTRE R ALONG THE NORMAL TOWARD THE TURN
         MULAL'WZIY
         RSHA'15
         STRAL'WZT1
         ENTAL'WZR
         MULAL'WZIX
         RSHA'15
         STRAL'WZT2
         ENTAL'WZDEL
         JPALP'WZTR
         ENTAL'WZCX         LEFT: X + R UY(IN), Y - R UX(IN)
         ADDAL'WZT1
         SRBANK'1
         ENTSR'011
         STRALB'WPXRI
         SRBANK'P
         ENTSR'0
         ENTAL'WZCY
         SUBAL'WZT2
         JP'WZTY
WZTR     ENTAL'WZCX         RIGHT: X - R UY(IN), Y + R UX(IN)
         SUBAL'WZT1
         SRBANK'1
         ENTSR'011
         STRALB'WPXRI
         SRBANK'P
         ENTSR'0
         ENTAL'WZCY
         ADDAL'WZT2
         SRBANK'1
WZTY     ENTSR'011
         STRALB'WPYRI
         SRBANK'P
         ENTSR'0
         ENTAL'WZR          THE ARC, 20626 COUNTS OF 360 PER DEG A RAD
         MULAL'WZADL
         DIVAL'WZ20626
         IJP'WZTRN
WZTF     ENTAL'WZI
         RJP'WZFLT
WZT0     ENTALK'0
         IJP'WZTRN
3*****
3
3 WZPTH: AL = THE FLIGHT-PATH ANGLE ATAN(WZRIS / WZRUN) OF THE SEGMENT ARRIVING
3 AT WAYPOINT WZI: RISE 4 PER FT X 2**14 / RUN 1 PER FT AT 2**16. RUN NOT
3 ABOVE 0, OR STEEPER THAN 45 DEG: A FAULT, AND 0 OR +-45 DEG.
3
         ROUTINE
WZPTH    0'0                A FLIGHT-PATH ANGLE
         ENTAL'WZRIS
         JPALP'LOK+2
         CPAL
         STRAL'WZMAG
         ENTAL'WZRUN
         JPALNG'WZPF
         JPALZ'WZPF
         ENTAL'WZMAG
         RSHAL'2
         CMAL'WZRUN
         JPALP'WZPF
         ENTAL'WZMAG
         MULAL'WZ16K
         DIVAL'WZRUN
         RJP'WZOCT
         JP'WZPS
WZPF     ENTAL'WZI
         RJP'WZFLT
         ENTAL'WZRUN
         JPALNG'WZP0
         JPALZ'WZP0
         ENTAL'WZ45
WZPS     STRAL'WZG
         ENTAL'WZRIS
         JPALP'WZP2
         ENTAL'WZG          DESCENDING
         CPAL
         IJP'WZPTH
WZP2     ENTAL'WZG
         IJP'WZPTH
WZP0     ENTALK'0
         IJP'WZPTH
WZSQP    CON'SQRT           SQRT, IN BANK 1
WZ30     CON'30             THE ARRAYS' 30 WAYPOINTS
WZ32K    CON'32768          2**15
WZ64K    CON'65536          2**16
WZ16K    CON'16384          2**14
WZ45     CON'16200          45 DEG AT 360 PER DEG
WZ90     CON'32400          90 DEG
WZ170    CON'61200          170 DEG
WZ180    CON'64800          180 DEG
WZ360    CON'129600         360 DEG
WZ20626  CON'20626          360 PER DEG X 57.2958 DEG PER RAD
WZ1185   CON'1185           2 X 10 X 100 / 1.68781 FT/S PER KT
WZA1     CON'65527          THE SERIES AT 2**16
WZA3     CON'-21647
WZA5     CON'11806
WZA7     CON'-5579
WZA9     CON'1365
WZSQ     RES'2              36-BIT WORDS: ADDA AND SUBA NEED EVEN ADDRESSES
WZQ      RES'2
WZQ2     RES'2
WZN      RES'1
WZI      RES'1
WZK      RES'1
WZARC    RES'1
WZPARC   RES'1
WZPD     RES'1
WZST     RES'1
WZRUN    RES'1
WZRIS    RES'1
WZSPD    RES'1
WZDX     RES'1
WZDY     RES'1
WZLL     RES'1
WZUX     RES'1
WZUY     RES'1
WZX      RES'1
WZS      RES'1
WZA      RES'1
WZB      RES'1
WZANG    RES'1
WZH      RES'1
WZE      RES'1
WZDEL    RES'1
WZADL    RES'1
WZIX     RES'1
WZIY     RES'1
WZCR     RES'1
WZDEN    RES'1
WZR      RES'1
WZD      RES'1
WZT1     RES'1
WZT2     RES'1
WZCX     RES'1
WZCY     RES'1
WZMAG    RES'1
WZLA     RES'30             THE LEGS' LENGTHS
WZXA     RES'30             THE LEGS' UNIT VECTORS
WZYA     RES'30
WZG      RES'1
3*****
