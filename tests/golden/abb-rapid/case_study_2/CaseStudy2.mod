MODULE CaseStudy2
    ! UKMS export for robot: FANUC ARC Mate 120iL
    CONST speeddata vUkms500 := [500,500,5000,1000];
    CONST speeddata vUkms600 := [600,500,5000,1000];
    CONST speeddata vUkms800 := [800,500,5000,1000];
    CONST jointtarget jHome := [[0.0000,-90.0000,180.0000,0.0000,0.0000,0.0000],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
    CONST jointtarget jTarget2 := [[11.1690,-88.5980,-178.5810,-89.9140,11.1680,134.9190],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
    CONST jointtarget jTarget3 := [[0.0000,-96.6380,154.3180,180.0000,-19.0440,-45.0000],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
    CONST jointtarget jTarget4 := [[0.0000,-101.3610,127.0490,0.0000,41.5900,0.0000],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];

    PROC main()
        ConfJ \On;
        ConfL \On;
        MoveAbsJ jHome \NoEOffs, vUkms500, fine, tool0;
        MoveAbsJ jTarget2 \NoEOffs, vUkms800, z20, tool0;
        MoveAbsJ jTarget3 \NoEOffs, vUkms600, z20, tool0;
        MoveAbsJ jTarget4 \NoEOffs, vUkms600, fine, tool0;
    ENDPROC
ENDMODULE
