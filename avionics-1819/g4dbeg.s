3*****
3
3 G4DBEG: THE 4D GUIDANCE (SECTION 3.3 (3)), AVIONICS-FIXED/G4DBEG.HPP (THE
3 LAW LINE BY LINE), DOCS/GUIDANCE.MD "G4DBEG". IN BANK 5 FROM 050000, WITH
3 WPINTZ (GUIDANCE.S), WHOSE TRAJECTORY IT FOLLOWS: THE STL CELLS IN BANK 1
3 THROUGH SR (SRBANK'1, ENTSR'011), THE WAYPOINT ARRAYS BY B (B = I - 1 FOR
3 WAYPOINT I), SR OFF FOR THE CONSTANTS, THE WORK WORDS, THE CALLS AND THE
3 RETURNS. A BANK-1 CALLER USES IRJP THROUGH A WORD CON'G4DBEG.
3 WPINTZ'S HELPERS ARE CALLED, NOT COPIED, SO THAT BOTH ROUTINES SEE ONE
3 LINE AND ONE ANGLE: WZLEG (A LEG'S ROOT AND UNIT VECTOR AT 2**15, FROM
3 WAYPOINT B+1), WZCRS (ATAN2 OF WZDY, WZDX), WZHALF (TO +-180 DEG), SQRT
3 (BANK 1) THROUGH WZSQP.
3 IN OPERATE, WITH IWPVAL SET, IWPERR CLEAR AND INWP .GE. 2, EVERY FRAME: THE
3 ACTIVE SEGMENT WITH SEQUENCING (GDLINE, GDARCS), THE ERRORS, H_REF (GDHREF)
3 AND THE REFERENCE BANK (GDBANK); AT IG4CNT = 0 THE PHANTOM (GDPHAN), AT A
3 MULTIPLE OF 4 THE SPEED COMMAND (GDSPD), AT 0 AFTER IT THE ARRIVALS
3 (GDARR); THEN THE CLOCK. THE FIRST FRAME STARTS ON THE LINE ARRIVING AT
3 THE WAYPOINT ICP (2..N, ELSE 2) AND TESTS THE CAPTURE (GDCAP).
3
         BANK'5
         ORG'0              050000, THE BANK'S FIRST WORD
         ROUTINE
G4DBEG   0'0                4D GUIDANCE
         SRBANK'1
         ENTSR'011
         ENTAL'MODE         I.C. (IMODE .LE. 0): NOTHING
         JPALNG'GDOUT
         JPALZ'GDOUT
         ENTAL'WPVAL        A TRAJECTORY, COMPUTED WITHOUT A FAULT
         JPALZ'GDOUT
         ENTAL'WPERR
         JPALNZ'GDOUT
         ENTAL'NWP          N = MIN(INWP, 30)
         SRBANK'P
         ENTSR'0
         CMAL'WZ30
         JPALNG'LOK+2
         ENTAL'WZ30
         STRAL'GDN
         ADDALK'-1
         STRAL'GDN1         N - 1: B OF THE LAST WAYPOINT
         ADDALK'-1
         JPALNG'GDOUT       FEWER THAN 2: NO PATH
         SRBANK'1
         ENTSR'011
         ENTAL'G4WP         THE FIRST FRAME (IG4WP 0): THE LINE TO WAYPOINT
         SRBANK'P           W = ICP WHERE 2..N (GDW, ELSE 0), ELSE TO 2;
         ENTSR'0            THE CLOCK FROM IWPTI(1) AT 20 PER S
         STRAL'GDFST
         JPALNZ'GDF1
         SRBANK'1
         ENTSR'011
         ENTAL'CP
         SRBANK'P
         ENTSR'0
         STRZ'GDW
         CMAL'GD2
         JPALNG'GDF0
         CMAL'GDN
         JPALP'LOK+2
         JP'GDF2
         CMAL'GDN
         JPALNZ'GDF0
GDF2     STRAL'GDW
GDF0     ENTAL'GDW
         JPALNZ'LOK+2
         ENTAL'GD2
         SRBANK'1
         ENTSR'011
         STRAL'G4WP
         STRZ'G4ARC
         ENTAL'WPTI
         LSHAL'1
         STRAL'G4TIM
         STRZ'G4CNT
         SRBANK'1
GDF1     ENTSR'011
         ENTAU'XNAV         P = (IXNAV, IYNAV) X 4: 1 PER FT
         LSHAU'2
         ENTAL'YNAV
         LSHAL'2
         SRBANK'P
         ENTSR'0
         STRAU'GDPX
         STRAL'GDPY
         SRBANK'1
         ENTSR'011
         ENTAL'G4WP         I = IG4WP WITHIN 2..N
         SRBANK'P
         ENTSR'0
         CMAL'GD2
         JPALP'LOK+2
         ENTALK'2
         CMAL'GDN
         JPALNG'LOK+2
         ENTAL'GDN
         STRAL'GDI
         STRZ'GDARC         THE ARC ONLY BEFORE THE LAST WAYPOINT
         CMAL'GDN
         JPALP'GDSEG
         SRBANK'1
         ENTSR'011
         ENTAL'G4ARC
         SRBANK'P
         ENTSR'0
         JPALZ'GDSEG
         ENTALK'-1
         STRAL'GDARC
GDSEG    ENTAL'GDARC        THE SEGMENT, AND ON TO THE NEXT WHILE PAST ITS
         JPALZ'GDSL         END: SEVERAL IN ONE FRAME IF NEED BE
         RJP'GDARCS
         JP'GDSE
GDSL     RJP'GDLINE
GDSE     ENTAL'GDPE
         JPALZ'GDSD
         ENTAL'GDARC
         JPALZ'GDSA
         ENTAL'GDI          PAST AN ARC: THE LINE TO THE NEXT WAYPOINT
         ADDALK'1
         STRAL'GDI
         STRZ'GDARC
         JP'GDSEG
GDSA     ENTALK'-1          PAST A LINE: ITS ARC
         STRAL'GDARC
         JP'GDSEG
GDSD     ENTAL'GDI
         ENTAU'GDARC
         SRBANK'1
         ENTSR'011
         STRAL'G4WP
         STRAU'G4ARC
         SRBANK'P
         ENTSR'0
         ENTAL'GDCRS        THE ERRORS AND THE COURSE ON THE SEGMENT
         ENTAU'GDSTA
         SRBANK'1
         ENTSR'011
         STRAL'G4EY
         STRAU'G4SAC
         SRBANK'P
         ENTSR'0
         ENTAL'GDCRC
         SRBANK'1
         ENTSR'011
         STRAL'G4PSR
         SRBANK'P
         ENTSR'0
         RJP'GDHREF         IG4EH = IHNAV - H_REF(IG4SAC)
         STRAL'GDT
         SRBANK'1
         ENTSR'011
         ENTAL'HNAV
         SRBANK'P
         ENTSR'0
         SUBAL'GDT
         SRBANK'1
         ENTSR'011
         STRAL'G4EH
         SRBANK'P
         ENTSR'0
         ENTAL'GDARC        IG4PHR: THE ARC'S BANK, 0 ON A LINE
         JPALZ'GDPH0
         RJP'GDBANK
         JP'GDPH1
GDPH0    ENTALK'0
         SRBANK'1
GDPH1    ENTSR'011
         STRAL'G4PHR
         SRBANK'P
         ENTSR'0
         ENTAL'GDFST        THE FIRST FRAME: THE CAPTURE
         JPALNZ'LOK+2
         RJP'GDCAP
         SRBANK'1
         ENTSR'011
         ENTAL'G4CNT        THE FRAMES SINCE THE PHANTOM'S UPDATE
         SRBANK'P
         ENTSR'0
         STRAL'GDFR
         JPALNZ'GDM1
         RJP'GDPHAN         0: THE PHANTOM
GDM1     ENTAL'GDFR         A MULTIPLE OF 4 (OF ITS MAGNITUDE: THE SHIFTS
         RSHAL'2            KEEP A ONES' COMPLEMENT NEGATIVE'S SIGN BITS)
         LSHAL'2
         CMAL'GDFR
         JPALNZ'GDM2
         RJP'GDSPD          THE SPEED COMMAND
GDM2     ENTAL'GDFR
         JPALNZ'GDM3
         RJP'GDARR          0, AFTER THE SPEED LAW: THE ARRIVALS
         SRBANK'1
GDM3     ENTSR'011
         ENTAL'G4TIM        THE CLOCK
         ADDALK'1
         STRAL'G4TIM
         ENTAL'G4CNT        0..199
         ADDALK'1
         SRBANK'P
         ENTSR'0
         CMAL'GD200
         JPALNG'LOK+2
         ENTALK'0
         SRBANK'1
         ENTSR'011
         STRAL'G4CNT
         SRBANK'P
GDOUT    ENTSR'0
         IJP'G4DBEG
3*****
3
3 GDCAP: THE FIRST FRAME'S CAPTURE OF WAYPOINT GDW. WHERE GDW IS NOT 0 AND
3 IWPVI(W-1) IS ABOVE 0, THE CLOCK IG4TIM = 2 IWPTI(W-1) - (IWPLI(W-1) -
3 IG4SAC) X 1185 / IWPVI(W-1): THE PHANTOM AT THE AIRCRAFT'S STATION.
3 IG4CPF SET WHERE ICP IS NOT 0 AND THE AIRCRAFT IS NOT ON THE LINE ARRIVING
3 AT W (NO W, OR SEQUENCED ON) WITH GDALG + IWPDI(W-1) .LE. -1000 (SECTION
3 4.2'S RULE: 1000 FT PLUS THE LINE'S LENGTH BEHIND W), ELSE CLEAR.
3
         ROUTINE
GDCAP    0'0                THE CAPTURE
         STRZ'GDCPF
         ENTAL'GDW
         JPALNZ'GDC1
         SRBANK'1
         ENTSR'011
         ENTAL'CP           NO W: THE FLAG WHERE A CAPTURE WAS ASKED
         SRBANK'P
         ENTSR'0
         JPALZ'GDC9
         JP'GDC8
GDC1     ENTB'GDW           B = W - 1
         ENTBKB'-1
         SRBANK'1
         ENTSR'011
         ENTALB'WPVI-1
         SRBANK'P
         ENTSR'0
         JPALNG'GDC2
         JPALZ'GDC2
         STRAL'GDDEN
         SRBANK'1
         ENTSR'011
         ENTALB'WPTI-1
         LSHAL'1
         SRBANK'P
         ENTSR'0
         STRAL'GDT
         SRBANK'1
         ENTSR'011
         ENTALB'WPLI-1      BEHIND THE STATION OF W-1
         SUBAL'G4SAC
         SRBANK'P
         ENTSR'0
         MULAL'WZ1185
         DIVAL'GDDEN
         STRAL'GDH
         ENTAL'GDT
         SUBAL'GDH
         SRBANK'1
         ENTSR'011
         STRAL'G4TIM
         SRBANK'P
GDC2     ENTSR'0
         ENTAL'GDW          ON THE LINE ARRIVING AT W
         SRBANK'1
         ENTSR'011
         CMAL'G4WP
         JPALNZ'GDC8
         ENTAL'G4ARC
         JPALNZ'GDC8
         ENTALB'WPDI-1
         SRBANK'P
         ENTSR'0
         ADDAL'GDALG
         CMAL'GDM999        ABOVE -1000 FT: THE RULE NOT MET
         JPALP'GDC8
         JP'GDC9
         SRBANK'P
GDC8     ENTSR'0
         ENTALK'-1
         STRAL'GDCPF
GDC9     ENTAL'GDCPF
         SRBANK'1
         ENTSR'011
         STRAL'G4CPF
         SRBANK'P
         ENTSR'0
         IJP'GDCAP
3*****
3
3 GDTRN: AL = THE TURN AT WAYPOINT AL (+ RIGHT, TO +-180 DEG), 0 AT THE ENDS
3 (1 AND N). B IS LEFT AT AL - 1 WHERE THERE IS A TURN.
3
         ROUTINE
GDTRN    0'0                A WAYPOINT'S TURN
         STRAL'GDJ
         ADDALK'-1
         JPALNG'GDT0
         JPALZ'GDT0         THE FIRST
         ENTAL'GDJ
         CMAL'GDN
         JPALP'GDT0         THE LAST
         ENTB'GDJ
         ENTBKB'-1
         SRBANK'1
         ENTSR'011
         ENTALB'WPCI
         SUBALB'WPCI-1
         SRBANK'P
         ENTSR'0
         RJP'WZHALF
         IJP'GDTRN
GDT0     ENTALK'0
         IJP'GDTRN
3*****
3
3 GDLINE: THE LINE ARRIVING AT WAYPOINT GDI, ON THE LEG FROM I-1 OF UNIT
3 VECTOR U: ALONG = (P - WP(I-1)) . U - IWPDI(I-1), GDCRS = (P - WP(I-1)) X
3 U, GDSTA = IWPLI(I-1) + ARC(I-1)/2 + ALONG, GDCRC = IWPCI(I-1), GDPE SET
3 WHERE I .LT. N AND ALONG REACHES THE STRAIGHT PART L - IWPDI(I-1) -
3 IWPDI(I), AND THEN THE REST NOT COMPUTED (THE NEXT SEGMENT'S REPLACE IT).
3
         ROUTINE
GDLINE   0'0                ON A LINE
         ENTB'GDI
         ENTBKB'-2
         RJP'WZLEG          THE LEG FROM WAYPOINT I-1
         ENTB'GDI
         ENTBKB'-1
         ENTAL'GDPX
         SRBANK'1
         ENTSR'011
         SUBALB'WPXI-1
         SRBANK'P
         ENTSR'0
         STRAL'GDDX
         ENTAL'GDPY
         SRBANK'1
         ENTSR'011
         SUBALB'WPYI-1
         SRBANK'P
         ENTSR'0
         STRAL'GDDY
         ENTAL'GDDX         ALONG, AT 2**15 IN THE PRODUCTS
         MULAL'WZUX
         STRAL'GDQ
         STRAU'GDQ+1
         ENTAL'GDDY
         MULAL'WZUY
         ADDA'GDQ
         RSHA'15
         SRBANK'1
         ENTSR'011
         SUBALB'WPDI-1
         SRBANK'P
         ENTSR'0
         STRAL'GDALG
         ENTAL'WZLL         THE STRAIGHT PART
         SRBANK'1
         ENTSR'011
         SUBALB'WPDI-1
         SUBALB'WPDI
         ENTAUB'WPCI-1      THE COURSE
         SRBANK'P
         ENTSR'0
         STRAL'GDSTR
         STRAU'GDCRC
         ENTALK'-1          PAST ITS END (NOT THE LAST LINE): THE NEXT
         STRAL'GDPE         SEGMENT REPLACES ALL THE REST, SO NOT COMPUTED
         ENTAL'GDI
         CMAL'GDN
         JPALP'GDL1
         ENTAL'GDALG
         CMAL'GDSTR
         JPALP'GDL9
GDL1     STRZ'GDPE
         ENTAL'GDDX         CROSS, + RIGHT
         MULAL'WZUY
         STRAL'GDQ
         STRAU'GDQ+1
         ENTAL'GDDY
         MULAL'WZUX
         SUBA'GDQ
         RSHA'15
         STRAL'GDCRS
         ENTAL'GDI          HALF THE ARC BEFORE THE LINE
         ADDALK'-1
         RJP'GDTRN
         JPALP'LOK+2
         CPAL
         STRAL'GDADL
         ENTB'GDI
         ENTBKB'-1
         SRBANK'1
         ENTSR'011
         ENTALB'WPRI-1
         SRBANK'P
         ENTSR'0
         MULAL'GDADL
         DIVAL'WZ20626
         RSHAL'1
         SRBANK'1
         ENTSR'011
         ADDALB'WPLI-1
         SRBANK'P
         ENTSR'0
         ADDAL'GDALG
         STRAL'GDSTA
GDL9     IJP'GDLINE
3*****
3
3 GDARCS: THE ARC AT WAYPOINT GDI ABOUT (IWPXRI, IWPYRI), THE TURN DELTA:
3 THETA = ATAN2(P - C) - THE ENTRY RADIUS'S COURSE (90 DEG LEFT OF THE
3 COURSE ARRIVING FOR A RIGHT TURN), IN THE TURN'S SENSE (GDSWP); GDCRS =
3 +-(R - /P - C/), GDSTA = IWPLI(I) - R /DELTA/ / 2 + R THETA (/ 20626),
3 GDCRC = IWPCI(I-1) +- THETA; GDPE SET WHERE DELTA IS 0 OR THETA REACHES
3 /DELTA/, AND THEN THE REST NOT COMPUTED.
3
         ROUTINE
GDARCS   0'0                ON AN ARC
         ENTALK'-1          PAST ITS END (NO TURN, OR THETA AT /DELTA/):
         STRAL'GDPE         THE NEXT SEGMENT REPLACES ALL THE REST
         ENTAL'GDI
         RJP'GDTRN
         STRAL'GDDEL
         JPALZ'GDA8
         JPALP'LOK+2
         CPAL
         STRAL'GDADL
         ENTAL'GDDEL        LEFT: DELTA .LT. 0 (NOT 0 HERE, SO ITS SIGN BIT)
         STRZ'GDLFT
         JPALP'LOK+3
         ENTALK'-1
         STRAL'GDLFT
         ENTB'GDI
         ENTBKB'-1
         ENTAL'GDPX         P - C
         SRBANK'1
         ENTSR'011
         SUBALB'WPXRI
         SRBANK'P
         ENTSR'0
         STRAL'GDRX
         STRAL'WZDX
         ENTAL'GDPY
         SRBANK'1
         ENTSR'011
         SUBALB'WPYRI
         SRBANK'P
         ENTSR'0
         ADDALK'0           -0 AS +0: WZCRS WOULD GIVE -180 FOR 180 DEG
         STRAL'GDRY
         STRAL'WZDY
         SRBANK'1
         ENTSR'011
         ENTALB'WPCI-1      THE ENTRY RADIUS, 90 DEG FROM THE COURSE IN
         ENTAUB'WPRI
         SRBANK'P
         ENTSR'0
         STRAL'GDIN
         STRAU'GDR
         ENTAL'GDLFT
         JPALNZ'GDA1
         ENTAL'GDIN
         SUBAL'WZ90
         JP'GDA2
GDA1     ENTAL'GDIN
         ADDAL'WZ90
GDA2     RJP'WZHALF
         STRAL'GDENT
         RJP'WZCRS          THETA, IN THE TURN'S SENSE
         SUBAL'GDENT
         RJP'WZHALF
         STRAL'GDSWP
         ENTAL'GDLFT
         JPALZ'GDA3
         ENTAL'GDSWP
         CPAL
         STRAL'GDSWP
GDA3     ENTAL'GDSWP        THETA AT /DELTA/: PAST ITS END
         CMAL'GDADL
         JPALP'GDA8
         STRZ'GDPE
         ENTAL'GDRX         /P - C/
         MULAL'GDRX
         STRAL'GDQ
         STRAU'GDQ+1
         ENTAL'GDRY
         MULAL'GDRY
         ADDA'GDQ
         IRJP'WZSQP
         STRAL'GDDIS
         ENTAL'GDLFT        CROSS, + RIGHT OF THE ARC
         JPALNZ'GDA4
         ENTAL'GDR
         SUBAL'GDDIS
         JP'GDA5
GDA4     ENTAL'GDDIS
         SUBAL'GDR
GDA5     STRAL'GDCRS
         ENTAL'GDR          THE STATION: HALF THE ARC BEFORE IWPLI(I)
         MULAL'GDADL
         DIVAL'WZ20626
         RSHAL'1
         STRAL'GDH
         ENTAL'GDR
         MULAL'GDSWP
         DIVAL'WZ20626
         STRAL'GDT
         SRBANK'1
         ENTSR'011
         ENTALB'WPLI
         SRBANK'P
         ENTSR'0
         SUBAL'GDH
         ADDAL'GDT
         STRAL'GDSTA
         ENTAL'GDLFT        THE COURSE
         JPALNZ'GDA6
         ENTAL'GDIN
         ADDAL'GDSWP
         JP'GDA7
GDA6     ENTAL'GDIN
         SUBAL'GDSWP
GDA7     RJP'WZHALF
         STRAL'GDCRC
GDA8     IJP'GDARCS
3*****
3
3 GDHREF: AL = H_REF AT THE STATION GDSTA, LINEAR IN S BETWEEN THE STATIONS
3 IWPLI WITH THE HEIGHTS IWPZI: IWPZI(1) BEFORE THE FIRST, IWPZI(N) AT OR
3 BEYOND THE LAST.
3
         ROUTINE
GDHREF   0'0                THE REFERENCE HEIGHT
         SRBANK'1
         ENTSR'011
         ENTAL'WPLI
         SRBANK'P
         ENTSR'0
         CMAL'GDSTA
         JPALNG'GDH1
         SRBANK'1
         ENTSR'011
         ENTAL'WPZI
         SRBANK'P
         ENTSR'0
         IJP'GDHREF
GDH1     ENTBK'1            THE SEGMENT K-1..K HOLDING S, B = K-1 FROM K = 2
GDH2     ENTAL'GDSTA
         SRBANK'1
         ENTSR'011
         CMALB'WPLI
         JPALNG'GDH4
         SRBANK'P
         ENTSR'0
         STRB'GDK
         ENTAL'GDK
         CMAL'GDN1
         JPALP'GDH5         THE LAST: S AT OR BEYOND IT
         ENTBKB'1
         JP'GDH2
         SRBANK'1
GDH4     ENTSR'011
         ENTALB'WPLI        RUN = IWPLI(K) - IWPLI(K-1)
         SUBALB'WPLI-1
         SRBANK'P
         ENTSR'0
         STRAL'GDRUN
         ENTAL'GDSTA
         SRBANK'1
         ENTSR'011
         SUBALB'WPLI-1
         SRBANK'P
         ENTSR'0
         STRAL'GDINT
         SRBANK'1
         ENTSR'011
         ENTALB'WPZI        IWPZI(K-1) + (IWPZI(K) - IWPZI(K-1)) INTO / RUN
         SUBALB'WPZI-1
         SRBANK'P
         ENTSR'0
         MULAL'GDINT
         DIVAL'GDRUN
         SRBANK'1
         ENTSR'011
         ADDALB'WPZI-1
         SRBANK'P
         ENTSR'0
         IJP'GDHREF
         SRBANK'1
GDH5     ENTSR'011
         ENTALB'WPZI
         SRBANK'P
         ENTSR'0
         IJP'GDHREF
3*****
3
3 GDBANK: AL = IG4PHR ON THE ARC AT WAYPOINT GDI: ATAN2(V**2/8/R, G) WITH V =
3 IVGNAV (100 PER FT/S: 1250 PER FT/S**2 OVER G = 40218 COUNTS), IN THE
3 TURN'S SENSE; 0 FOR A RADIUS NOT ABOVE 0.
3
         ROUTINE
GDBANK   0'0                THE REFERENCE BANK
         ENTAL'GDI
         RJP'GDTRN
         STRAL'GDDEL
         ENTB'GDI
         ENTBKB'-1
         SRBANK'1
         ENTSR'011
         ENTALB'WPRI
         SRBANK'P
         ENTSR'0
         JPALNG'GDB0
         JPALZ'GDB0
         STRAL'GDR
         SRBANK'1
         ENTSR'011
         ENTAL'VGNAV
         MULAL'VGNAV
         RSHA'3
         SRBANK'P
         ENTSR'0
         DIVAL'GDR
         STRAL'WZDY
         ENTAL'GDG
         STRAL'WZDX
         RJP'WZCRS
         STRAL'GDT
         ENTAL'GDDEL        LEFT (AN ARC IS ACTIVE ONLY WHERE ITS TURN IS NOT 0)
         JPALP'GDB1
         ENTAL'GDT
         CPAL
         IJP'GDBANK
GDB1     ENTAL'GDT
         IJP'GDBANK
GDB0     ENTALK'0
         IJP'GDBANK
3*****
3
3 GDPHAN: THE PHANTOM ON THE SCHEDULE AT T = IG4TIM / 2 (10 PER S): BETWEEN
3 WAYPOINTS K-1 AND K, F = (T - IWPTI(K-1)) / (IWPTI(K) - IWPTI(K-1)) AT
3 2**15, IG4SPH = IWPLI(K-1) + DL F (2 V1 + DV F) / (V1 + V2), IG4VR = V1 +
3 DV F; BEFORE IWPTI(1) WAYPOINT 1, AT OR AFTER IWPTI(N) THE LAST.
3
         ROUTINE
GDPHAN   0'0                THE PHANTOM
         SRBANK'1
         ENTSR'011
         ENTAL'G4TIM
         RSHAL'1
         SRBANK'P
         ENTSR'0
         STRAL'GDT
         SRBANK'1
         ENTSR'011
         CMAL'WPTI
         JPALP'GDP1
         ENTAL'WPLI         BEFORE THE SCHEDULE: WAYPOINT 1
         ENTAU'WPVI
         STRAL'G4SPH
         STRAU'G4VR
         SRBANK'P
         ENTSR'0
         IJP'GDPHAN
GDP1     ENTBK'1            B = K-1 FROM K = 2
         SRBANK'P
GDP2     ENTSR'0
         ENTAL'GDT
         SRBANK'1
         ENTSR'011
         CMALB'WPTI
         JPALNG'GDP4
         SRBANK'P
         ENTSR'0
         STRB'GDK
         ENTAL'GDK
         CMAL'GDN1
         JPALP'GDP3         AFTER THE LAST
         ENTBKB'1
         JP'GDP2
         SRBANK'1
GDP3     ENTSR'011
         ENTALB'WPLI
         ENTAUB'WPVI
         STRAL'G4SPH
         STRAU'G4VR
         SRBANK'P
         ENTSR'0
         IJP'GDPHAN
         SRBANK'1
GDP4     ENTSR'011
         ENTALB'WPTI        THE FRACTION
         SUBALB'WPTI-1
         SRBANK'P
         ENTSR'0
         STRAL'GDDEN
         ENTAL'GDT
         SRBANK'1
         ENTSR'011
         SUBALB'WPTI-1
         SRBANK'P
         ENTSR'0
         MULAL'WZ32K
         DIVAL'GDDEN
         STRAL'GDF
         SRBANK'1
         ENTSR'011
         ENTALB'WPVI        DV F
         SUBALB'WPVI-1
         SRBANK'P
         ENTSR'0
         MULAL'GDF
         RSHA'15
         STRAL'GDDV
         SRBANK'1
         ENTSR'011
         ENTALB'WPLI        DL F
         SUBALB'WPLI-1
         SRBANK'P
         ENTSR'0
         MULAL'GDF
         RSHA'15
         STRAL'GDRUN
         SRBANK'1
         ENTSR'011
         ENTALB'WPVI-1      V1 + V2
         ADDALB'WPVI
         SRBANK'P
         ENTSR'0
         STRAL'GDDEN
         SRBANK'1
         ENTSR'011
         ENTALB'WPVI-1      2 V1 + DV F
         ADDALB'WPVI-1
         SRBANK'P
         ENTSR'0
         ADDAL'GDDV
         MULAL'GDRUN
         DIVAL'GDDEN
         SRBANK'1
         ENTSR'011
         ADDALB'WPLI-1
         STRAL'G4SPH
         ENTALB'WPVI-1
         SRBANK'P
         ENTSR'0
         ADDAL'GDDV
         SRBANK'1
         ENTSR'011
         STRAL'G4VR
         SRBANK'P
         ENTSR'0
         IJP'GDPHAN
3*****
3
3 GDSPD: IG4SRF = IG4SPH + (IG4VR IG4CNT / 2**5) X 3540 / 2**17 (FT: 1.68781
3 FT/S PER KT / 100 / 20 FRAMES PER S), IG4DS = IG4SAC - IG4SRF, IG4VC =
3 IG4VR - IG4DS X 64715 / 2**16 (K_S = 1/60 1/S), WITHIN IWPVMN(I) AND,
3 WHERE IT IS NOT 0, IWPVMX(I) OF THE ACTIVE WAYPOINT.
3
         ROUTINE
GDSPD    0'0                THE SPEED COMMAND
         SRBANK'1
         ENTSR'011
         ENTAL'G4VR
         MULAL'G4CNT
         RSHA'5
         SRBANK'P
         ENTSR'0
         MULAL'GD3540
         RSHA'17
         SRBANK'1
         ENTSR'011
         ADDAL'G4SPH
         STRAL'G4SRF
         ENTAL'G4SAC
         SUBAL'G4SRF
         STRAL'G4DS
         SRBANK'P
         ENTSR'0
         MULAL'GDKS
         RSHA'16
         STRAL'GDT
         SRBANK'1
         ENTSR'011
         ENTAL'G4VR
         SRBANK'P
         ENTSR'0
         SUBAL'GDT
         ENTB'GDI
         ENTBKB'-1
         SRBANK'1
         ENTSR'011
         CMALB'WPVMN
         JPALP'LOK+2
         ENTALB'WPVMN
         STRAL'G4VC
         ENTALB'WPVMX       0: NO UPPER LIMIT
         JPALZ'GDS1
         CMAL'G4VC
         JPALP'GDS1
         STRAL'G4VC
         SRBANK'P
GDS1     ENTSR'0
         IJP'GDSPD
3*****
3
3 GDARR: IG4DT = IG4DS X 1185 / (2 IG4VR) (WPINTZ'S 1185), IG4ETA =
3 IWPTI(IG4WP) - IG4DT, IG4ETL = IWPTI(N) - IG4DT; NOTHING WHERE IG4VR IS NOT
3 ABOVE 0.
3
         ROUTINE
GDARR    0'0                THE TIMES OF ARRIVAL
         SRBANK'1
         ENTSR'011
         ENTAL'G4VR
         JPALNG'GDR9
         JPALZ'GDR9
         ADDAL'G4VR
         SRBANK'P
         ENTSR'0
         STRAL'GDDEN
         SRBANK'1
         ENTSR'011
         ENTAL'G4DS
         SRBANK'P
         ENTSR'0
         MULAL'WZ1185
         DIVAL'GDDEN
         SRBANK'1
         ENTSR'011
         STRAL'G4DT
         ENTB'G4WP
         ENTBKB'-1
         ENTALB'WPTI
         SUBAL'G4DT
         STRAL'G4ETA
         SRBANK'P
         ENTSR'0
         ENTB'GDN1
         SRBANK'1
         ENTSR'011
         ENTALB'WPTI
         SUBAL'G4DT
         STRAL'G4ETL
         SRBANK'P
GDR9     ENTSR'0
         IJP'GDARR
GD2      CON'2              THE FIRST LINE ARRIVES AT WAYPOINT 2
GDM999   CON'-999           A FOOT SHORT OF THE CAPTURE'S 1000 FT
GD200    CON'200            FRAMES BETWEEN THE PHANTOM'S UPDATES: 10 S
GD3540   CON'3540           1.68781 / 100 / 20 X 2**22
GDKS     CON'64715          K_S: 0.98748 X 2**16
GDG      CON'40218          G AT 1250 PER FT/S**2
GDQ      RES'2              A 36-BIT WORD AT AN EVEN ADDRESS FOR ADDA, SUBA
GDN      RES'1
GDFST    RES'1
GDW      RES'1
GDCPF    RES'1
GDN1     RES'1
GDI      RES'1
GDARC    RES'1
GDPE     RES'1
GDPX     RES'1
GDPY     RES'1
GDCRS    RES'1
GDSTA    RES'1
GDCRC    RES'1
GDT      RES'1
GDFR     RES'1
GDJ      RES'1
GDDX     RES'1
GDDY     RES'1
GDALG    RES'1
GDSTR    RES'1
GDADL    RES'1
GDDEL    RES'1
GDLFT    RES'1
GDRX     RES'1
GDRY     RES'1
GDIN     RES'1
GDR      RES'1
GDENT    RES'1
GDSWP    RES'1
GDDIS    RES'1
GDH      RES'1
GDK      RES'1
GDRUN    RES'1
GDINT    RES'1
GDDEN    RES'1
GDF      RES'1
GDDV     RES'1
3*****
