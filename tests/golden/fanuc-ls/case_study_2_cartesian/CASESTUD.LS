/PROG  CASESTUD
/ATTR
OWNER		= MNEDITOR;
COMMENT		= "CaseStudy2";
PROG_SIZE	= 0;
CREATE		= DATE 24-01-01  TIME 12:00:00;
MODIFIED	= DATE 24-01-01  TIME 12:00:00;
FILE_NAME	= ;
VERSION		= 0;
LINE_COUNT	= 6;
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
   3:J P[1:Home] 50% FINE    ;
   4:J P[2:Target2] 80% CNT20    ;
   5:J P[3:Target3] 60% CNT25    ;
   6:J P[4:Target4] 60% FINE    ;
/POS
P[1:"Home"]{
   GP1:
	UF : 1, UT : 1,
	J1=     0.000 deg,	J2=   -90.000 deg,	J3=   180.000 deg,
	J4=     0.000 deg,	J5=     0.000 deg,	J6=     0.000 deg
};
P[2:"Target2"]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'F U T, 0, 0, 0',
	X =  1112.995  mm,	Y =   200.011  mm,	Z =  1575.060  mm,
	W =    90.047 deg,	P =    45.000 deg,	R =   -89.966 deg
};
P[3:"Target3"]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 1, 0',
	X =  1000.498  mm,	Y =     0.000  mm,	Z =  1300.255  mm,
	W =    90.000 deg,	P =   -45.000 deg,	R =   -90.000 deg
};
P[4:"Target4"]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'F U T, 0, 0, 0',
	X =   800.247  mm,	Y =     0.000  mm,	Z =  1000.752  mm,
	W =     0.000 deg,	P =    90.000 deg,	R =   180.000 deg
};
/END
