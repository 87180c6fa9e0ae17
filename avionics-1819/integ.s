3*****
3
3 THE INTEGRATORS: Z(I) = Z(I) + DZ(I) (INTEGG, INTEGN) OR + DZ(I)/10 (INTEGC),
3 LIMITED TO +-Y(I) BY LIMIT WHERE Y(I) IS NOT ZERO. B COUNTS THE ELEMENTS DOWN.
3
         BANK'1
         ORG'02500
         ROUTINE
INTEGG   0'0                UNITY GAIN INTEGRATORS ZG(14)
         ENTBK'13
GLOOP    ENTALB'ZG
         ADDALB'DZG
         ENTAUB'YG
         JPAUZ'GSTR         NO LIMIT
         RJP'LIMIT
GSTR     STRALB'ZG
         BJP'GLOOP
         IJP'INTEGG
         ROUTINE
INTEGN   0'0                UNITY GAIN INTEGRATORS ZN(12)
         ENTBK'11
NLOOP    ENTALB'ZN
         ADDALB'DZN
         ENTAUB'YN
         JPAUZ'NSTR         NO LIMIT
         RJP'LIMIT
NSTR     STRALB'ZN
         BJP'NLOOP
         IJP'INTEGN
         ROUTINE
INTEGC   0'0                1/10 GAIN INTEGRATORS ZC(18)
         ENTBK'17
CLOOP    ENTAUB'DZC
         RSHA'18            DZC(I) IN A
         DIVAL'D10
         ADDALB'ZC
         ENTAUB'YC
         JPAUZ'CSTR         NO LIMIT
         RJP'LIMIT
CSTR     STRALB'ZC
         BJP'CLOOP
         IJP'INTEGC
3*****
