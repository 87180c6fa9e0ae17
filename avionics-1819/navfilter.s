3*****
3
3 DIRCOS: THE BODY TO RUNWAY DIRECTION COSINES FROM PHI, THETA, PSI (3-2-1,
3 SINCOS AT 2**15), BY ROWS INTO DCBR(1..9): C11 = CT CP, C12 = (SF ST) CP -
3 CF SP, C13 = (CF ST) CP + SF SP, C21 = CT SP, C22 = (SF ST) SP + CF CP,
3 C23 = (CF ST) SP - SF CP, C31 = -ST, C32 = SF CT, C33 = CF CT, EVERY
3 PRODUCT SHIFTED 15. AVIONICS-FIXED/NAVFILTER.HPP.
3
         BANK'1
         ORG'04602
         ROUTINE
DIRCOS   0'0                DIRECTION COSINES
         ENTAL'PHI
         RJP'SINCOS
         STRAL'DCSF
         STRAU'DCCF
         ENTAL'THETA
         RJP'SINCOS
         STRAL'DCST
         STRAU'DCCT
         ENTAL'PSI
         RJP'SINCOS
         STRAL'DCSP
         STRAU'DCCP
         ENTAL'DCSF         SF ST
         MULAL'DCST
         RSHA'15
         STRAL'DCSFST
         ENTAL'DCCF         CF ST
         MULAL'DCST
         RSHA'15
         STRAL'DCCFST
         ENTAL'DCCT         C11
         MULAL'DCCP
         RSHA'15
         STRAL'DCBR
         ENTAL'DCCF         C12
         MULAL'DCSP
         RSHA'15
         STRAL'DCT
         ENTAL'DCSFST
         MULAL'DCCP
         RSHA'15
         SUBAL'DCT
         STRAL'DCBR+1
         ENTAL'DCSF         C13
         MULAL'DCSP
         RSHA'15
         STRAL'DCT
         ENTAL'DCCFST
         MULAL'DCCP
         RSHA'15
         ADDAL'DCT
         STRAL'DCBR+2
         ENTAL'DCCT         C21
         MULAL'DCSP
         RSHA'15
         STRAL'DCBR+3
         ENTAL'DCCF         C22
         MULAL'DCCP
         RSHA'15
         STRAL'DCT
         ENTAL'DCSFST
         MULAL'DCSP
         RSHA'15
         ADDAL'DCT
         STRAL'DCBR+4
         ENTAL'DCSF         C23
         MULAL'DCCP
         RSHA'15
         STRAL'DCT
         ENTAL'DCCFST
         MULAL'DCSP
         RSHA'15
         SUBAL'DCT
         STRAL'DCBR+5
         ENTAL'DCST         C31
         CPAL
         STRAL'DCBR+6
         ENTAL'DCSF         C32
         MULAL'DCCT
         RSHA'15
         STRAL'DCBR+7
         ENTAL'DCCF         C33
         MULAL'DCCT
         RSHA'15
         STRAL'DCBR+8
         IJP'DIRCOS
DCSF     RES'1
DCCF     RES'1
DCST     RES'1
DCCT     RES'1
DCSP     RES'1
DCCP     RES'1
DCSFST   RES'1
DCCFST   RES'1
DCT      RES'1
3*****
3
3 INERAC: PER RUNWAY AXIS THE SUM OF CIJ X FJ IN THE ACCUMULATOR (FX, FY AT
3 1000 PER G, FZ = 4 ACCZB), SHIFTED 15 TO 1000 PER G, X 33737 SHIFTED 10 TO
3 1024 PER FT/S**2; AZNAV (UP) = -(THE Z AXIS) - 32946 (GRAVITY).
3
         ORG'05607
         ROUTINE
INERAC   0'0                INERTIAL ACCELERATIONS
         ENTAL'ACCZB
         LSHAL'2
         STRAL'IAFZ
         ENTBK'0
         RJP'IAROW
         STRAL'AXNAV
         ENTBK'3
         RJP'IAROW
         STRAL'AYNAV
         ENTBK'6
         RJP'IAROW
         CPAL
         SUBAL'IAG
         STRAL'AZNAV
         IJP'INERAC
3
3 IAROW: AL = ROW B/3 OF DCBR TIMES (ACCXB, ACCYB, IAFZ), 1024 PER FT/S**2.
3
IAROW    0'0
         ENTALB'DCBR
         MULAL'ACCXB
         STRAL'IAS
         STRAU'IAS+1
         ENTALB'DCBR+1
         MULAL'ACCYB
         ADDA'IAS
         STRAL'IAS
         STRAU'IAS+1
         ENTALB'DCBR+2
         MULAL'IAFZ
         ADDA'IAS
         RSHA'15
         MULAL'IAK
         RSHA'10
         IJP'IAROW
3*****
3
3 INERGM: VGNAV = SQRT(XDNAV**2 + YDNAV**2) X 25 SHIFTED 4 (100 PER FT/S);
3 BELOW 16 FT/S GAMNV = 0, ELSE T = HDNAV 2**15/VG LIMITED TO 0.5, S = T**2,
3 GAMNV = T (1 - S (1/3 - S/5)) X 20626, EACH PRODUCT SHIFTED 15.
3
         ROUTINE
INERGM   0'0                GROUND SPEED AND PATH ANGLE
         ENTAL'YDNAV
         MULAL'YDNAV
         STRAL'IAS
         STRAU'IAS+1
         ENTAL'XDNAV
         MULAL'XDNAV
         ADDA'IAS
         RJP'SQRT
         STRAL'IGVG
         MULAL'IG25
         RSHA'4
         STRAL'VGNAV
         ENTAL'IGVG
         CMAL'IG16
         JPALP'IGPATH
         STRZ'GAMNV         TOO SLOW FOR A PATH ANGLE
         IJP'INERGM
IGPATH   ENTAL'HDNAV
         MULAL'NV32K
         DIVAL'IGVG
         ENTAU'IGHALF
         RJP'LIMIT
         STRAL'IGT
         MULAL'IGT
         RSHA'15
         STRAL'IGS
         MULAL'IG6554
         RSHA'15
         STRAL'IAS
         ENTAL'IGC3
         SUBAL'IAS
         MULAL'IGS
         RSHA'15
         STRAL'IAS
         ENTAL'NV32K
         SUBAL'IAS
         MULAL'IGT
         RSHA'15
         MULAL'NV20626
         RSHA'15
         STRAL'GAMNV
         IJP'INERGM
3
3 WORKING STORAGE AND CONSTANTS, AT THE END OF THE AREA'S SPACE. THE DOUBLE
3 WORD (ADDA) AT AN EVEN ADDRESS.
3
         ORG'05760
IAS      RES'2
IAFZ     RES'1
IGVG     RES'1
IGT      RES'1
IGS      RES'1
IAK      CON'33737          32.174 X 1.024 X 2**10
IAG      CON'32946          1 G AT 1024 PER FT/S**2
IG25     CON'25             64 TO 100 PER FT/S, X 2**4
IG16     CON'1024           16 FT/S AT 64 PER FT/S
IGHALF   CON'16384          0.5 AT 2**15
IG6554   CON'6554           1/5 AT 2**15
IGC3     CON'10923          1/3 AT 2**15
3*****
