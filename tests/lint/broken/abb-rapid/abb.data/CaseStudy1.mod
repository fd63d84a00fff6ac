MODULE CaseStudy1
    ! UKMS export for robot: ABB IRB6400
    CONST speeddata vUkms250 := [250,500,5000];
    CONST speeddata vUkms500 := [500,500,5000,1000];
    CONST speeddata vUkms1000 := [1000,500,5000,1000];
    CONST jointtarget jHome := [[0.0000,90.0000,0.0000,0.0000,0.0000,0.0000],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
    CONST jointtarget jP1 := [[-29.4960,-120.8260,175.6570,58.4770,133.7800,-80.2170],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
    CONST robtarget pP2 := [[1399.503,-450.242,875.508],[0.27059970,-0.65328583,0.65327868,0.27059268],[-1,0,-1,2],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
    CONST robtarget pP3 := [[1399.500,-250.248,875.494],[0.27059696,-0.65328358,0.65327865,0.27060091],[-1,0,-1,2],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
    CONST robtarget pP4 := [[1399.504,-50.263,875.497],[0.27059596,-0.65327801,0.65328670,0.27059593],[-1,0,-1,2],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
    CONST robtarget pP5 := [[1399.507,150.240,875.501],[0.27059969,-0.65328065,0.65328066,0.27060042],[0,0,-1,2],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
    CONST robtarget pP6 := [[1399.496,350.254,875.493],[0.27059843,-0.65328377,0.65327725,0.27060238],[0,0,-1,2],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];

    PROC main()
        ConfJ \On;
        ConfL \On;
        ! start at home
        MoveAbsJ jHome \NoEOffs, vUkms500, fine, tool0;
        ! approach the cube edge
        MoveAbsJ jP1 \NoEOffs, vUkms1000, fine, tool0;
        MoveL pP2, vUkms250, z10, tool0;
        MoveL pP3, vUkms250, z10, tool0;
        MoveL pP4, vUkms250, z10, tool0;
        MoveL pP5, vUkms250, z10, tool0;
        MoveL pP6, vUkms250, fine, tool0;
        ! back home
        MoveAbsJ jHome \NoEOffs, vUkms500, fine, tool0;
    ENDPROC
ENDMODULE
