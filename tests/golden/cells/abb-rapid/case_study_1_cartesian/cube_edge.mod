MODULE cube_edge
    ! UKMS export for robot: ABB IRB6400
    CONST speeddata vUkms250 := [250,500,5000,1000];
    CONST speeddata vUkms500 := [500,500,5000,1000];
    CONST robtarget pP1 := [[1399.500,-650.250,875.500],[0.27059805,-0.65328148,0.65328148,0.27059805],[-1,-2,0,1],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
    CONST robtarget pP2 := [[1399.500,-450.250,875.500],[0.27059805,-0.65328148,0.65328148,0.27059805],[-1,-2,0,1],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
    CONST robtarget pP3 := [[1399.500,-250.250,875.500],[0.27059805,-0.65328148,0.65328148,0.27059805],[-1,-2,0,1],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
    CONST robtarget pP4 := [[1399.500,-50.250,875.500],[0.27059805,-0.65328148,0.65328148,0.27059805],[-1,-2,0,1],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
    CONST robtarget pP5 := [[1399.500,150.250,875.500],[0.27059805,-0.65328148,0.65328148,0.27059805],[0,-2,0,1],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
    CONST robtarget pP6 := [[1399.500,350.250,875.500],[0.27059805,-0.65328148,0.65328148,0.27059805],[0,-2,0,1],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
    CONST jointtarget jHome := [[0.0000,90.0000,0.0000,-87.5406,0.0000,87.5406],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];

    PROC main()
        ConfJ \On;
        ConfL \On;
        MoveJ pP1, vUkms500, fine, tool0;
        MoveL pP2, vUkms250, z10, tool0;
        MoveL pP3, vUkms250, z10, tool0;
        MoveL pP4, vUkms250, z10, tool0;
        MoveL pP5, vUkms250, z10, tool0;
        MoveL pP6, vUkms250, fine, tool0;
        MoveAbsJ jHome \NoEOffs, vUkms500, fine, tool0;
    ENDPROC
ENDMODULE
