/PROG  CASESTUX
/ATTR
OWNER		= MNEDITOR;
COMMENT		= "CaseStudy1";
PROG_SIZE	= 0;
CREATE		= DATE 24-01-01  TIME 12:00:00;
MODIFIED	= DATE 24-01-01  TIME 12:00:00;
FILE_NAME	= ;
VERSION		= 0;
LINE_COUNT	= 14;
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
   3:  ! start at home ;
   4:J P[1:Home] 50% FINE    ;
   5:  ! approach the cube ;
   6:  ! edge ;
   7:J P[2:P1] 100% FINE    ;
   8:L P[3:P2] 250mm/sec CNT10    ;
   9:L P[4:P3] 250mm/sec CNT10    ;
  10:L P[5:P4] 250mm/sec CNT10    ;
  11:L P[6:P5] 250mm/sec CNT10    ;
  12:L P[7:P6] 250mm/sec FINE    ;
  13:  ! back home ;
  14:J P[1:Home] 50% FINE    ;
/POS
P[1:"Home"]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'F U T, 0, 0, 0',
	X =  1688.000  mm,	Y =     0.000  mm,	Z =  2075.000  mm,
	W =     0.000 deg,	P =    90.000 deg,	R =     0.000 deg
};
P[2:"P1"]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'F D T, 0, 0, 0',
	X =  1399.505  mm,	Y =  -650.252  mm,	Z =   875.503  mm,
	W =  -180.000 deg,	P =    45.000 deg,	R =   -89.999 deg
};
P[3:"P2"]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'F D T, 0, 0, 0',
	X =  1399.503  mm,	Y =  -450.242  mm,	Z =   875.508  mm,
	W =  -179.999 deg,	P =    45.000 deg,	R =   -89.999 deg
};
P[4:"P3"]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'F D T, 0, 0, 0',
	X =  1399.500  mm,	Y =  -250.248  mm,	Z =   875.494  mm,
	W =   180.000 deg,	P =    45.000 deg,	R =   -90.000 deg
};
P[5:"P4"]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'F D T, 0, 0, 0',
	X =  1399.504  mm,	Y =   -50.263  mm,	Z =   875.497  mm,
	W =   180.000 deg,	P =    45.000 deg,	R =   -90.001 deg
};
P[6:"P5"]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'F D T, 0, 0, 0',
	X =  1399.507  mm,	Y =   150.240  mm,	Z =   875.501  mm,
	W =   180.000 deg,	P =    45.000 deg,	R =   -90.000 deg
};
P[7:"P6"]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'F D T, 0, 0, 0',
	X =  1399.496  mm,	Y =   350.254  mm,	Z =   875.493  mm,
	W =   180.000 deg,	P =    45.000 deg,	R =   -89.999 deg
};
/END
