/PROG  CUBE_EDG
/ATTR
OWNER		= MNEDITOR;
COMMENT		= "cube edge";
PROG_SIZE	= 0;
CREATE		= DATE 24-01-01  TIME 12:00:00;
MODIFIED	= DATE 24-01-01  TIME 12:00:00;
FILE_NAME	= ;
VERSION		= 0;
LINE_COUNT	= 9;
MEMORY_SIZE	= 0;
PROTECT		= READ_WRITE;
TCD:  STACK_SIZE	= 0,
      TASK_PRIORITY	= 50,
      TIME_SLICE	= 0,
      BUSY_LAMP_OFF	= 0,
      ABORT_REQUEST	= 0,
      PAUSE_REQUEST	= 0;
DEFAULT_GROUP	= 1,*,*,*,*;
CONTROL_CODE	= 00000000 00000000;
/MN
   1:  UFRAME_NUM=1 ;
   2:  UTOOL_NUM=1 ;
   3:J P[1:P1] 50% FINE    ;
   4:L P[2:P2] 250mm/sec CNT10    ;
   5:L P[3:P3] 250mm/sec CNT10    ;
   6:L P[4:P4] 250mm/sec CNT10    ;
   7:L P[5:P5] 250mm/sec CNT10    ;
   8:L P[6:P6] 250mm/sec FINE    ;
   9:J P[7:Home] 50% FINE    ;
/POS
P[1:"P1"]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =  1399.500  mm,	Y =  -650.250  mm,	Z =   875.500  mm,
	W =   180.000 deg,	P =    45.000 deg,	R =   -90.000 deg
};
P[2:"P2"]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =  1399.500  mm,	Y =  -450.250  mm,	Z =   875.500  mm,
	W =   180.000 deg,	P =    45.000 deg,	R =   -90.000 deg
};
P[3:"P3"]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =  1399.500  mm,	Y =  -250.250  mm,	Z =   875.500  mm,
	W =   180.000 deg,	P =    45.000 deg,	R =   -90.000 deg
};
P[4:"P4"]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =  1399.500  mm,	Y =   -50.250  mm,	Z =   875.500  mm,
	W =   180.000 deg,	P =    45.000 deg,	R =   -90.000 deg
};
P[5:"P5"]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =  1399.500  mm,	Y =   150.250  mm,	Z =   875.500  mm,
	W =   180.000 deg,	P =    45.000 deg,	R =   -90.000 deg
};
P[6:"P6"]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =  1399.500  mm,	Y =   350.250  mm,	Z =   875.500  mm,
	W =   180.000 deg,	P =    45.000 deg,	R =   -90.000 deg
};
P[7:"Home"]{
   GP1:
	UF : 1, UT : 1,
	J1=     0.000 deg,	J2=    90.000 deg,	J3=     0.000 deg,
	J4=   -87.541 deg,	J5=     0.000 deg,	J6=    87.541 deg
};
/END
