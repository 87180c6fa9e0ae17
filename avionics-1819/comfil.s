3*****
3
3 COMFIL: THE THIRD-ORDER COMPLEMENTARY FILTER PER AXIS X, Y, H (GNC-NOTES C4),
3 AVIONICS-FIXED/NAVFILTER.HPP. IN BANK 4 (THE REPORT'S NAVIGATION PROGRAM,
3 TABLE 3.1): ITS CODE, CONSTANTS AND WORKING STORAGE HERE, THE STL CELLS IN
3 BANK 1 THROUGH SR (SRBANK'1, ENTSR'011), SR OFF FOR THE CONSTANTS, THE CALLS
3 AND THE RETURNS. A BANK-1 CALLER USES IRJP THROUGH A WORD CON'COMFIL (STLEXC DOES
3 NOT CALL IT YET: DOCS/NAVIGATION.MD); LIMIT (BANK 1) IS CALLED THROUGH LIMP.
3 FIRST FRAME (NAVIN CLEAR): THE INITIAL CONDITION. THEN THE HEIGHT SOURCE
3 (RADAR 2, MLS/ILS ELEVATION 3, BARO 1), THE SWITCH CLOCK NAVSW, THE HEIGHT
3 AXIS, AND EITHER DEAD RECKONING (NAVSL 0) OR THE HORIZONTAL AXES ON THE FIX.
3 PER AXIS (FAXIS): X RESIDUE += V 0.8 + K1 E/2**12, X += RESIDUE/D; V RESIDUE
3 += A 0.2 + B 0.0125 + K2 E/2**10, V += RESIDUE/64; B += K3 E/2**12.
3
         BANK'4
         ORG'00100
         ROUTINE
COMFIL   0'0                COMPLEMENTARY FILTER
         SRBANK'1
         ENTSR'011
         ENTAL'NAVIN
         JPALNZ'CFRUN
         ENTAL'XCG          INITIAL CONDITION
         STRAL'XNAV
         ENTAL'YCG
         STRAL'YNAV
         ENTAL'HCG
         STRAL'HNAV
         ENTAL'VGND         VGND C11, 100 TO 64 PER FT/S
         MULAL'DCBR
         RSHA'15
         SRBANK'P
         ENTSR'0
         MULAL'CF20972
         RSHA'15
         SRBANK'1
         ENTSR'011
         STRAL'XDNAV
         ENTAL'VGND         VGND C21
         MULAL'DCBR+3
         RSHA'15
         SRBANK'P
         ENTSR'0
         MULAL'CF20972
         RSHA'15
         SRBANK'1
         ENTSR'011
         STRAL'YDNAV
         ENTAL'HDTCM
         SRBANK'P
         ENTSR'0
         MULAL'CF20972
         RSHA'15
         SRBANK'1
         ENTSR'011
         STRAL'HDNAV
         ENTBK'2            RESIDUES, BIASES, RESIDUALS OF THE 3 AXES
CFCLR    STRZB'NAVR
         STRZB'DNVR
         STRZB'BNAV
         STRZB'NERR
         BJP'CFCLR
         ENTAL'NAVSL
         STRAL'NAVLS
         STRZ'HSRC
         STRZ'NAVSW
         STRZ'NAVFH
         STRZ'NAVFV
         ENTALK'-1
         STRAL'NAVIN
         SRBANK'P
         ENTSR'0
         IJP'COMFIL
3
3 THE HEIGHT FIX IN AL, ITS SOURCE IN B.
3
         SRBANK'1
CFRUN    ENTSR'011          SR ON AT THE JUMP, AS THE CHECK FOLLOWS THE SOURCE
         ENTBK'2            RADAR
         ENTAL'RDVAL
         JPALZ'CFNRAD
         ENTAL'RDALT
         CMAL'RADLM
         JPALNG'CFHFIX      VALID AND BELOW RADLM
CFNRAD   ENTBK'3            ELEVATION
         ENTAL'NAVSL
         ADDALK'-2
         JPALNZ'CFNMLS
         ENTAL'DS14
         JPALZ'CFBARO
         ENTAL'HMLS
         JP'CFHFIX
CFNMLS   ADDALK'-1
         JPALNZ'CFBARO      NOT ILS
         ENTAL'HILS
         JP'CFHFIX
CFBARO   ENTBK'1            BARO
         ENTAL'ZCG
         SUBAL'RNALT
         SRBANK'P           SWITCHES: NAVSL - NAVLS, HSRC - SOURCE
CFHFIX   ENTSR'0
         STRAL'CFH
         STRB'CFSRC
         SRBANK'1
         ENTSR'011
         ENTAL'NAVSL
         SUBAL'NAVLS
         SRBANK'P
         ENTSR'0
         STRAL'CFHSW
         SRBANK'1
         ENTSR'011
         ENTAL'HSRC
         SRBANK'P
         ENTSR'0
         SUBAL'CFSRC
         STRAL'CFVSW
         JPALNZ'CFSW0
         ENTAL'CFHSW
         JPALNZ'CFSW0
         SRBANK'1
         ENTSR'011
         ENTAL'NAVSW
         SRBANK'P
         ENTSR'0
         CMAL'CF32K
         JPALP'CFSWOK       HELD AT 32767
         ADDALK'1
         JP'CFSWST
CFSW0    ENTALK'0           A SWITCH: THE CLOCK RESTARTS
         SRBANK'1
CFSWST   ENTSR'011
         STRAL'NAVSW
         SRBANK'P
         ENTSR'0
CFSWOK   ENTAL'CFSRC
         SRBANK'1
         ENTSR'011
         STRAL'HSRC
         ENTAL'NAVSL
         STRAL'NAVLS
         SRBANK'P
         ENTSR'0
         STRAL'CFNAV
         SRBANK'1           EH = HEIGHT - HNAV - NAVR(3)/256
         ENTSR'011
         ENTAL'NAVR+2
         RSHAL'8
         SRBANK'P
         ENTSR'0
         STRAL'CFT
         ENTAL'CFH
         SRBANK'1
         ENTSR'011
         SUBAL'HNAV
         SRBANK'P
         ENTSR'0
         SUBAL'CFT
         STRAL'CFE
         ENTAL'CFVSW
         JPALZ'CFVFD
         SRBANK'1           A HEIGHT SWITCH: THE GATE
         ENTSR'011
         ENTAL'NAVGV
         SRBANK'P
         ENTSR'0
         STRAL'CFGT
         ENTAL'CFE
         RJP'BEYOND
         SRBANK'1
         ENTSR'011
         STRAL'NAVFV
         SRBANK'P
         ENTSR'0
CFVFD    ENTAL'CFE
         ENTBK'1            NAVFV
         RJP'FADE
         STRAL'CFE
         SRBANK'1
         ENTSR'011
         STRAL'NERR+2
         SRBANK'P
         ENTSR'0
         ENTB'CFSRC         THE SOURCE'S GAINS
         ENTBB'CFGV-1
         STRB'CFG
         ENTALK'256         H IN 1/4 FT COUNTS
         ENTBK'2
         RJP'FAXIS
         ENTAL'CFNAV
         JPALNZ'CFFIX
         ENTBK'0            DEAD RECKONING
         RJP'RECKON
         ENTBK'1
         RJP'RECKON
         IJP'COMFIL
CFFIX    ENTB'CFNAV         B = THE FIX'S CELLS AFTER XILS, YILS
         ENTBB'CFFXO-1
         SRBANK'1
         ENTSR'011
         ENTALB'XILS
         SUBAL'XNAV
         SRBANK'P
         ENTSR'0
         STRAL'CFDX
         SRBANK'1
         ENTSR'011
         ENTALB'YILS
         SUBAL'YNAV
         SRBANK'P
         ENTSR'0
         ENTBK'1
         RJP'HRES
         STRAL'CFEY
         ENTAL'CFDX
         ENTBK'0
         RJP'HRES
         STRAL'CFEX
         ENTAL'CFHSW
         JPALZ'CFHFD
         SRBANK'1           A NAVAID SWITCH: THE GATE ON EITHER AXIS
         ENTSR'011
         ENTAL'NAVGH
         SRBANK'P
         ENTSR'0
         STRAL'CFGT
         ENTAL'CFEX
         RJP'BEYOND
         JPALNZ'CFHST
         ENTAL'CFEY
         RJP'BEYOND
         SRBANK'1
CFHST    ENTSR'011
         STRAL'NAVFH
         SRBANK'P
         ENTSR'0
CFHFD    ENTAL'CFEX         X BEFORE Y: X'S FADE MAY END IT
         ENTBK'0            NAVFH
         RJP'FADE
         STRAL'CFEX
         ENTAL'CFEY
         ENTBK'0
         RJP'FADE
         STRAL'CFEY
         ENTAL'CFEX
         SRBANK'1
         ENTSR'011
         STRAL'NERR
         SRBANK'P
         ENTSR'0
         ENTAL'CFEY
         SRBANK'1
         ENTSR'011
         STRAL'NERR+1
         SRBANK'P
         ENTSR'0
         ENTB'CFNAV         THE NAVAID'S GAINS
         ENTBB'CFGH-1
         STRB'CFG
         ENTAL'CFEX
         STRAL'CFE
         ENTAL'CF4096       X, Y IN 4 FT COUNTS
         ENTBK'0
         RJP'FAXIS
         ENTAL'CFEY
         STRAL'CFE
         ENTAL'CF4096
         ENTBK'1
         RJP'FAXIS
         IJP'COMFIL
3
3 HRES: AL = FIX - X ON AXIS B, E = 16 LIMIT(AL, 4095) - NAVR(B)/256.
3
HRES     0'0
         ENTAU'CF4095
         IRJP'LIMP
         LSHAL'4
         STRAL'CFT
         SRBANK'1
         ENTSR'011
         ENTALB'NAVR
         RSHAL'8
         SRBANK'P
         ENTSR'0
         STRAL'CFT2
         ENTAL'CFT
         SUBAL'CFT2
         IJP'HRES
3
3 BEYOND: AL = -1 IF CFGT < ABS(AL), ELSE 0.
3
BEYOND   0'0
         JPALP'BYABS
         CPAL
BYABS    STRAL'CFT
         ENTAL'CFGT
         CMAL'CFT
         JPALNG'BYSET
         ENTALK'0
         IJP'BEYOND
BYSET    ENTALK'-1
         IJP'BEYOND
3
3 FADE: AL = E; WHILE THE FLAG NAVFH(B) IS SET AND NAVSW < NAVFD, E NAVSW/NAVFD
3 (THE FLAG CLEARED WHEN THE FADE HAS RUN OUT); THEN LIMITED TO 2047.
3
FADE     0'0
         STRAL'CFFE
         SRBANK'1
         ENTSR'011
         ENTALB'NAVFH
         JPALZ'FDLIM
         ENTAL'NAVSW
         CMAL'NAVFD
         JPALNG'FDRUN
         STRZB'NAVFH        RUN OUT
         JP'FDLIM
         SRBANK'P
FDRUN    ENTSR'0
         ENTAL'CFFE
         SRBANK'1
         ENTSR'011
         MULAL'NAVSW
         DIVAL'NAVFD
         SRBANK'P
         ENTSR'0
         STRAL'CFFE
         JP'FDLIM2
FDLIM    ENTSR'0
FDLIM2   ENTAL'CFFE
         ENTAU'CF2047
         IRJP'LIMP
         IJP'FADE
3
3 FAXIS: ONE AXIS B (0 X, 1 Y, 2 H), AL = D (4096 X Y, 256 H), E IN CFE, THE
3 GAINS KNAV(CFG+1..CFG+3).
3
FAXIS    0'0
         STRAL'CFD
         STRB'CFAX
         ENTB'CFG
         ENTAL'CFE          K1 E/2**12
         SRBANK'1
         ENTSR'011
         MULALB'KNAV
         RSHA'12
         SRBANK'P
         ENTSR'0
         STRAL'CFP1
         ENTAL'CFE          K2 E/2**10
         SRBANK'1
         ENTSR'011
         MULALB'KNAV+1
         RSHA'10
         SRBANK'P
         ENTSR'0
         STRAL'CFP2
         ENTAL'CFE          K3 E/2**12
         SRBANK'1
         ENTSR'011
         MULALB'KNAV+2
         RSHA'12
         SRBANK'P
         ENTSR'0
         STRAL'CFP3
         ENTB'CFAX
         SRBANK'1           THE POSITION: V 0.8 + K1 E
         ENTSR'011
         ENTALB'XDNAV
         SRBANK'P
         ENTSR'0
         MULAL'CF26214
         RSHA'15
         ADDAL'CFP1
         SRBANK'1
         ENTSR'011
         ADDALB'NAVR
         SRBANK'P
         ENTSR'0
         MULAL'CF1          THE SUM IN A, FOR THE QUOTIENT AND RESIDUE
         DIVAL'CFD
         STRAU'CFT          THE RESIDUE
         SRBANK'1
         ENTSR'011
         ADDALB'XNAV
         STRALB'XNAV
         SRBANK'P
         ENTSR'0
         ENTAL'CFT
         ADDALK'0           A -0 REMAINDER TO +0, AS THE FIXED FORM'S SUM - Q D
         SRBANK'1
         ENTSR'011
         STRALB'NAVR
         ENTALB'AXNAV       THE VELOCITY: A 0.2 + B 0.0125 + K2 E
         SRBANK'P
         ENTSR'0
         MULAL'CF6554
         RSHA'15
         STRAL'CFT
         SRBANK'1
         ENTSR'011
         ENTALB'BNAV
         SRBANK'P
         ENTSR'0
         MULAL'CF410
         RSHA'15
         ADDAL'CFT
         ADDAL'CFP2
         SRBANK'1
         ENTSR'011
         ADDALB'DNVR
         SRBANK'P
         ENTSR'0
         MULAL'CF1
         DIVAL'CF64
         STRAU'CFT          THE RESIDUE
         SRBANK'1
         ENTSR'011
         ADDALB'XDNAV
         STRALB'XDNAV
         SRBANK'P
         ENTSR'0
         ENTAL'CFT
         ADDALK'0           A -0 REMAINDER TO +0, AS THE FIXED FORM'S SUM - Q D
         SRBANK'1
         ENTSR'011
         STRALB'DNVR
         ENTALB'BNAV        THE BIAS: K3 E
         SRBANK'P
         ENTSR'0
         ADDAL'CFP3
         SRBANK'1
         ENTSR'011
         STRALB'BNAV
         SRBANK'P
         ENTSR'0
         IJP'FAXIS
3
3 RECKON: DEAD RECKONING ON AXIS B (0 X, 1 Y): V = VAIR + WND, THE BIAS BLED
3 BY B/32, THE POSITION INTEGRATED; THE RESIDUE OF V AND THE RESIDUAL CLEARED.
3
RECKON   0'0
         SRBANK'1
         ENTSR'011
         ENTALB'VXAIR
         ADDALB'WNDX
         STRALB'XDNAV
         STRZB'DNVR
         STRZB'NERR
         ENTALB'BNAV
         SRBANK'P
         ENTSR'0
         MULAL'CF1024
         RSHA'15
         STRAL'CFT
         SRBANK'1
         ENTSR'011
         ENTALB'BNAV
         SRBANK'P
         ENTSR'0
         SUBAL'CFT
         SRBANK'1
         ENTSR'011
         STRALB'BNAV
         ENTALB'XDNAV
         SRBANK'P
         ENTSR'0
         MULAL'CF26214
         RSHA'15
         SRBANK'1
         ENTSR'011
         ADDALB'NAVR
         SRBANK'P
         ENTSR'0
         MULAL'CF1
         DIVAL'CF4096
         STRAU'CFT          THE RESIDUE
         SRBANK'1
         ENTSR'011
         ADDALB'XNAV
         STRALB'XNAV
         SRBANK'P
         ENTSR'0
         ENTAL'CFT
         ADDALK'0           A -0 REMAINDER TO +0, AS THE FIXED FORM'S SUM - Q D
         SRBANK'1
         ENTSR'011
         STRALB'NAVR
         SRBANK'P
         ENTSR'0
         IJP'RECKON
3
3 CONSTANTS AND WORKING STORAGE (BANK 4).
3
LIMP     CON'LIMIT          LIMIT, IN BANK 1
CFGV     CON'12,15,9        KNAV OFFSET BY HEIGHT SOURCE: BARO, RADAR, ELEVATION
CFGH     CON'3,0,6,3        BY NAVAID: TACAN, MLS, ILS, VOR/DME (TACAN'S)
CFFXO    CON'XTCN-XILS,XMLS-XILS,0,XVDM-XILS   FIX CELLS AFTER XILS: TACAN, MLS, ILS, VOR/DME
CF1      CON'1
CF64     CON'64
CF410    CON'410            0.0125 AT 2**15
CF1024   CON'1024           1/32 AT 2**15
CF2047   CON'2047           THE RESIDUAL'S LIMIT
CF4095   CON'4095           THE DIFFERENCE'S LIMIT
CF4096   CON'4096
CF6554   CON'6554           0.2 AT 2**15
CF20972  CON'20972          100 TO 64 PER FT/S AT 2**15
CF26214  CON'26214          0.8 AT 2**15
CF32K    CON'32767          THE SWITCH CLOCK'S HOLD
CFT      RES'1
CFT2     RES'1
CFH      RES'1
CFSRC    RES'1
CFNAV    RES'1
CFHSW    RES'1
CFVSW    RES'1
CFE      RES'1
CFEX     RES'1
CFEY     RES'1
CFDX     RES'1
CFGT     RES'1
CFFE     RES'1
CFG      RES'1
CFD      RES'1
CFAX     RES'1
CFP1     RES'1
CFP2     RES'1
CFP3     RES'1
