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
	UF : 1, UT : 1,
	J1=    11.169 deg,	J2=   -88.598 deg,	J3=  -178.581 deg,
	J4=   -89.914 deg,	J5=    11.168 deg,	J6=   134.919 deg
};
P[3:"Target3"]{
   GP1:
	UF : 1, UT : 1,
	J1=     0.000 deg,	J2=   -96.638 deg,	J3=   154.318 deg,
	J4=   180.000 deg,	J5=   -19.044 deg,	J6=   -45.000 deg
};
P[4:"Target4"]{
   GP1:
	UF : 1, UT : 1,
	J1=     0.000 deg,	J2=  -101.361 deg,	J3=   127.049 deg,
	J4=     0.000 deg,	J5=    41.590 deg,	J6=     0.000 deg
};
/END
