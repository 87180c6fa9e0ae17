3*****
3
3 THIS ROUTINE LOADS THE LATERAL INTEGRATOR
3
         INCLUDE'stl.inc
         BANK'1
         ORG'02340
         ROUTINE
LATINT   0'0                LATERAL INTEGRATOR LOAD
         STRAL'DZG5
         ENTAL'ZG5
         MULAL'LATD2
         DIVAL'D1000
         ADDAL'PHICOM
         STRAL'PHICOM
         JPALP'LOK+2
         CPAL
         ADDALK'-1800
         JPALP'CLRLIN
         ENTAL'HORNAV
         JPALNZ'LOK+2
CLRLIN   STRZ'DZG5
         IJP'LATINT
3*****
