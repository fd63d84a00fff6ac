MODULE CaseStudy2
    ! UKMS export for robot: FANUC ARC Mate 120iL
    CONST speeddata vUkms500 := [500,500,5000,1000];
    CONST speeddata vUkms600 := [600,500,5000,1000];
    CONST speeddata vUkms800 := [800,500,5000,1000];
    CONST jointtarget jHome := [[0.0000,-90.0000,180.0000,0.0000,0.0000,0.0000],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
    CONST robtarget pTarget2 := [[1112.995,200.011,1575.060],[0.27052553,0.65347370,-0.27067144,-0.65308884],[0,-1,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
    CONST robtarget pTarget3 := [[1000.498,0.000,1300.255],[0.65328148,0.27059805,-0.65328148,-0.27059805],[0,2,-1,1],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
    CONST robtarget pTarget4 := [[800.247,0.000,1000.752],[0.00000000,0.70710678,0.00000000,-0.70710678],[0,0,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];

    PROC main()
        ConfJ \On;
        ConfL \On;
        MoveAbsJ jHome \NoEOffs, vUkms500, fine, tool0;
        MoveJ pTarget2, vUkms800, z20, tool0;
        MoveJ pTarget3, vUkms600, z20, tool0;
        MoveJ pTarget4, vUkms600, fine, tool0;
    ENDPROC
ENDMODULE
