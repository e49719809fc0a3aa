' TROBSTOP.BAS - built by "python -m labrun.flatten build"
' from TESTS/SRC/TROBSTOP.BAS with LIB/KINEMAT.BAS, LIB/SERLINE.BAS,
' LIB/ROBOTIO.BAS, LIB/TESTKIT.BAS.
' Edit those files and build again, or edit this one and run
' "python -m labrun.flatten split": it puts every part back into its
' file by the ==== marker lines, so leave the markers as they are.
'==== LIB/KINEMAT.BAS: heading and DECLAREs ====
' KINEMAT.BAS - where the TeachMover's hand is, and what it takes to put it
' somewhere else: the forward and backward solutions of Appendix B of the
' Lab 1 handout, with every range check of the handout's listing.
'
' Uses: none
'
' Units: inches for X, Y, Z, radius and hand opening; degrees for pitch,
' roll, azimuth and elevation (what students type); radians inside.
'
' Frames: the origin is on the table under the shoulder, X points forward,
' Y to the robot's left, Z up.  Shell coordinates, which a search over the
' reach sphere thinks in, are centred on the shoulder joint (0, 0, H):
' azimuth about Z from +X towards +Y, elevation above the horizontal,
' radius from the shoulder.  Roll is measured in the arm's frame
' (rollFrame% = KINROLLARM) or the Cartesian frame (KINROLLCARTESIAN);
' the handout's flag R1 is that argument.
'
' Registers: the controller's six position registers in half-steps, zero
' at the home pose where @RESET is given (X=5, Y=0, Z=0, pitch -90, roll 0,
' hand closed).  Motor 6 also turns when the elbow does (J6 = E + G), so
' the hand's own opening is register 6 minus register 3.
'
' Record parameters are declared AS ANY: in the single-file SEARCH.BAS the
' DECLAREs stand before the TYPE blocks, which QBasic needs to have seen
' before it meets a type name.

DECLARE FUNCTION KinAtan2# (y#, x#)
DECLARE FUNCTION KinBackward% (pose AS ANY, rollFrame%, steps AS ANY)
DECLARE FUNCTION KinDetail$ ()
DECLARE FUNCTION KinFail% (code%, value#)
DECLARE FUNCTION KinReason$ (code%)
DECLARE FUNCTION KinRound& (x#)
DECLARE SUB KinCartesianToShell (x!, y!, z!, azimuth!, elevation!, radius!)
DECLARE SUB KinForward (steps AS ANY, rollFrame%, pose AS ANY)
DECLARE SUB KinSetPose (pose AS ANY, x!, y!, z!, pitch!, roll!, grip!)
DECLARE SUB KinShellToCartesian (azimuth!, elevation!, radius!, x!, y!, z!)
'==== LIB/SERLINE.BAS: heading and DECLAREs ====
' SERLINE.BAS - time-outs that survive midnight, and CR-terminated replies
' read from a COM port without ever blocking.
'
' Uses: none
'
' INPUT #n on a COM port waits for ever when nothing answers (a robot that
' is switched off, a cable in the wrong socket), so every reply is gathered
' here by polling LOC and taking what has arrived with INPUT$, until a
' carriage return comes or the time allowed runs out.  Each caller keeps
' its own "pending$" string: the bytes that arrived after the last complete
' line belong to the next reply and must not be lost.
'
' Status codes (SERxxx) are returned by SerReadLine%.

DECLARE FUNCTION ElapsedSince! (startTime!)
DECLARE FUNCTION SerReadLine% (fileNum%, pending$, timeoutSec!, lineText$)
DECLARE SUB SerTakeWaiting (fileNum%, pending$)
DECLARE SUB SerDiscard (fileNum%, pending$)
'==== LIB/ROBOTIO.BAS: heading and DECLAREs ====
' ROBOTIO.BAS - the TeachMover on a serial port: Appendix A of the Lab 1
' handout made callable, with every acknowledgment read and checked.
'
' Uses: SERLINE, KINEMAT
'
' Rules this module keeps, because the robot needs them:
'  * Every command's acknowledgment is read before the next command is
'    sent; otherwise the controller's input overflows and it stops
'    listening.  A command started with RobStart... must be finished with
'    RobPollAck% (or RobAwaitAck%) before anything else is sent.
'  * Nothing waits for ever: each reply has a deadline (TIMER based, so
'    midnight does not matter).  A robot that is off or unplugged gives
'    ROBTIMEOUT and a message within seconds.
'  * The position the program believes in (RobotAt) is only trusted while
'    Robot.PosKnown is true: after a STOP, a time-out, @CLOSE, @SET or @RUN
'    it is read back from the controller with @READ.  (Registers count
'    commanded half-steps: a slipping cable is invisible to them.)
'
' Every function returns a status (ROBxxx); RobMessage$ says in words what
' went wrong.  Nothing here prints.
'
' Non-blocking use, so the sensor can be read while the arm moves:
'     status% = RobStartCartesian%(ROBAUTOSPEED, pose, KINROLLARM)
'     IF status% = ROBOK THEN
'         DO
'             ... read the sensor ...
'             status% = RobPollAck%
'         LOOP WHILE status% = ROBMOVING
'     END IF
' and status% then says how the move ended.

DECLARE FUNCTION RobArm% (newArm$)
DECLARE FUNCTION RobAwaitAck% ()
DECLARE FUNCTION RobCanSend% ()
DECLARE FUNCTION RobCartesian% (sp%, pose AS ANY, rollFrame%)
DECLARE FUNCTION RobCloseHand% (sp%)
DECLARE FUNCTION RobCommand% (text$, allowedSec!)
DECLARE FUNCTION RobDelay% (n%)
DECLARE FUNCTION RobFail% (code%, text$)
DECLARE FUNCTION RobIsInteger% (text$)
DECLARE FUNCTION RobJointRate! (noLoadRadPerSec!, fullLoadRadPerSec!, stepsPerRad!)
DECLARE FUNCTION RobLongestSteps& (moveSteps AS ANY)
DECLARE FUNCTION RobMessage$ ()
DECLARE FUNCTION RobMoveSeconds! (sp%, moveSteps AS ANY)
DECLARE FUNCTION RobMoveTo% (sp%, target AS ANY)
DECLARE FUNCTION RobNoSlipRate! ()
DECLARE FUNCTION RobOpen% (portName$)
DECLARE FUNCTION RobParseRead% (report$)
DECLARE FUNCTION RobPollAck% ()
DECLARE FUNCTION RobQDump% (fileName$)
DECLARE FUNCTION RobQWrite% (stepValues$)
DECLARE FUNCTION RobRead% ()
DECLARE FUNCTION RobReset% ()
DECLARE FUNCTION RobResume% (sp%)
DECLARE FUNCTION RobRun% (stepNumber%)
DECLARE FUNCTION RobSafeSpeed% (moveSteps AS ANY)
DECLARE FUNCTION RobSetLoad% (ounces!)
DECLARE FUNCTION RobSetOutputs% (bits%)
DECLARE FUNCTION RobStart% (text$, allowedSec!, kind%)
DECLARE FUNCTION RobStartCartesian% (sp%, pose AS ANY, rollFrame%)
DECLARE FUNCTION RobStartMoveTo% (sp%, target AS ANY)
DECLARE FUNCTION RobStartStep% (sp%, moveSteps AS ANY)
DECLARE FUNCTION RobStep% (sp%, moveSteps AS ANY)
DECLARE FUNCTION RobStepJoints% (sp%, baseSteps&, shoulderSteps&, elbowSteps&, pitchSteps&, rollSteps&, gripSteps&)
DECLARE FUNCTION RobStepRate! (sp%)
DECLARE FUNCTION RobTrain% (sp%, allowedSec!)
DECLARE FUNCTION RobWhere% (rollFrame%, pose AS ANY)
DECLARE FUNCTION RobStepText$ (sp%, moveSteps AS ANY)
DECLARE SUB RobClose ()
DECLARE SUB RobLimitRate (rate!, moving%, noLoadRadPerSec!, fullLoadRadPerSec!, stepsPerRad!)
'==== LIB/TESTKIT.BAS: heading and DECLAREs ====
' TESTKIT.BAS - the checks and the summary line shared by the BASIC unit
' tests in TESTS/ (SEARCH.BAS does not use it).
'
' Uses: none
'
' Each failed check prints one line starting "FAIL:"; TestSummary prints
' the last line, "N passed, N failed", and ends the program with SYSTEM.
' (QBasic 1.1's SYSTEM takes no exit status, so the summary line is the
' verdict: the test runners read it.)

DECLARE SUB Check (ok%, what$)
DECLARE SUB CheckNear (actual#, expected#, tolerance#, what$)
DECLARE SUB TestSummary ()
'==== TESTS/SRC/TROBSTOP.BAS: heading and DECLAREs ====
' TROBSTOP.BAS - the pendant's STOP key in the middle of a move.
'
' Uses: ROBOTIO, TESTKIT
'
' Needs TESTS/TROBSTOP.TOML beside it: the bench's STOP key is pressed
' 3 s of virtual time after the run starts, while the long base move below
' (1000 half-steps at sp 200, about 7.6 s) is under way, and at 20 s,
' while the hand closes slowly from 2 in open (started at 17 s, about 16 s
' long).  Run by "python -m labrun basic-tests"; prints "N passed, N
' failed" last.

DECLARE SUB TestStopDuringClose (started!)
DECLARE SUB TestStopAndResume ()
'==== LIB/KINEMAT.BAS: module-level code ====

TYPE PoseRecord
    X AS SINGLE
    Y AS SINGLE
    Z AS SINGLE
    Pitch AS SINGLE
    Roll AS SINGLE
    Grip AS SINGLE
END TYPE

TYPE StepRecord
    J1 AS LONG
    J2 AS LONG
    J3 AS LONG
    J4 AS LONG
    J5 AS LONG
    J6 AS LONG
END TYPE

CONST KINPI = 3.141592653589793#
CONST KINDEGPERRAD = 57.29577951308232#

' Table B-1, with the signs of the handout's listing (S2 = -S1): half-steps
' per radian of each joint, and of the hand per inch of opening.
CONST KINSTEPSBASE = 1125
CONST KINSTEPSSHOULDER = -1125
CONST KINSTEPSELBOW = -661.2
CONST KINSTEPSWRIST = -244.4
CONST KINSTEPSHAND = 371

' Table B-2.  The listing sets H = 7.625; the table gives 7.68 in (195.0
' mm), which is what the arm was measured to be, so H follows the table.
CONST KINSHOULDERHEIGHT = 7.68
CONST KINARMLENGTH = 7
CONST KINHANDLENGTH = 3.8

' The listing's P1..P5: half-steps from all joint angles zero to the home
' pose.  (Both wrist motors have the same offset.)
CONST KINHOMEBASE = 0
CONST KINHOMESHOULDER = -508
CONST KINHOMEELBOW = 1162
CONST KINHOMEWRIST = 384

CONST KINROLLARM = 0
CONST KINROLLCARTESIAN = 1

' The listing's limits (degrees and inches).
CONST KINBASELIMIT = 90
CONST KINNEARRADIUS = 4
CONST KINNEARHEIGHT = 15
CONST KINMAXREACH = 17.8
CONST KINBASECLEARX = 2.25
CONST KINBASECLEARZ = 1.25
CONST KINBASECLEARWRIST = 3.5
CONST KINBASECLEARPITCH = -90
CONST KINSHOULDERMAX = 144
CONST KINSHOULDERMIN = -35
CONST KINELBOWMAX = 149
CONST KINWRISTBEND = 90
CONST KINHALFTURN = 180
CONST KINROLLLIMIT = 270
CONST KINMAXOPENING = 3

' Why a pose cannot be reached (KinBackward%'s result), in the order the
' listing checks them.
CONST KINOK = 0
CONST KINBASERANGE = 1
CONST KINTOOCLOSE = 2
CONST KINREACHRANGE = 3
CONST KINHITSBASE = 4
CONST KINARMREACH = 5
CONST KINSHOULDERRANGE = 6
CONST KINELBOWRANGE = 7
CONST KINPITCHRANGE = 8
CONST KINROLLRANGE = 9
CONST KINHANDRANGE = 10

' The last refusal of KinBackward%, for KinDetail$.
DIM SHARED KinLastCode AS INTEGER
DIM SHARED KinLastValue AS DOUBLE
'==== LIB/SERLINE.BAS: module-level code ====

CONST SECONDSPERDAY = 86400
' INPUT$ on a file opened FOR RANDOM may take at most the record length,
' 128 bytes unless OPEN gave LEN=.
CONST SERCHUNKMAX = 128
' No reply of either device comes near this; more without a CR is noise.
CONST SERLINEMAX = 255
CONST SERCR = 13
CONST SERLF = 10

CONST SEROK = 0
CONST SERTIMEOUT = 1
CONST SERGARBLED = 2
'==== LIB/ROBOTIO.BAS: module-level code ====

' The handout's OPEN "COM2:9600,N,8,1,CS,DS,CD": the TeachMover's cable
' does not drive the modem lines, so their time-outs are switched off.
CONST ROBLINESETTINGS = ":9600,N,8,1,CS0,DS0,CD0"

' Appendix A's speed formula: half-steps/s = 1843200 / (256 * |sp - 255|).
CONST ROBCLOCKHZ = 1843200
CONST ROBCLOCKDIVIDER = 256
CONST ROBSPEEDBASE = 255
CONST ROBMAXSPEED = 245
CONST ROBAUTOSPEED = -1

' No-slip rates from Appendix A's sp paragraph (half-steps/s): 400 with no
' load (sp 238 by its words; the formula gives 423.5 there, so the slower
' figure is the safe one), 206 with 8 oz and 99 with the rated 16 oz.
' "Heavy objects must be lifted slowly": these bind the shoulder, which
' lifts the load; every motor keeps under the 400.
CONST ROBNOSLIPEMPTY = 400
CONST ROBNOSLIPHALF = 206
CONST ROBNOSLIPFULL = 99
CONST ROBHALFLOAD = 8
CONST ROBFULLLOAD = 16

' The handout's joint table, rad/s at no load and at full load.  Both
' wrist motors share one entry; the hand motor has no rate in it.
CONST ROBBASENOLOAD = .42
CONST ROBBASEFULLLOAD = .37
CONST ROBSHOULDERNOLOAD = .36
CONST ROBSHOULDERFULLLOAD = .15
CONST ROBELBOWNOLOAD = .82
CONST ROBELBOWFULLLOAD = .23
CONST ROBWRISTNOLOAD = 2.02
CONST ROBWRISTFULLLOAD = 1.31
' Between no load and full load a joint's no-slip speed falls as Appendix
' A's figures do: at half load by this share of its whole drop (0.645 from
' its 400, 206 and 99 half-steps/s; 0.654 from the rates of its sp codes
' 238, 221 and 183), rounded up to stay on the safe side of both.
CONST ROBHALFLOADDROP = .66

' Acknowledgments (Appendix A).
CONST ROBACKREFUSED = 0
CONST ROBACKDONE = 1
CONST ROBACKSTOPPED = 2

' Time allowed for replies, seconds.  A move may take its computed time
' times ROBMOVESLACK (the controller ramps its speed up and down) plus
' ROBREPLYSECONDS.
CONST ROBREPLYSECONDS = 2
CONST ROBMOVESLACK = 1.5
CONST ROBDUMPQUIETSECONDS = 1
' @CLOSE closes the hand at most its whole opening (3 in of 371 half-steps).
CONST ROBHANDTRAVEL = 1113

' @READ's last number: 256 * last key + input byte (Table A-3).
CONST ROBKEYFACTOR = 256
CONST ROBREADFIELDS = 7
' A register is a 16-bit number: at most a sign and five digits.
CONST ROBMAXNUMBERLENGTH = 6
CONST ROBMAXOUTPUTS = 511
CONST ROBMAXDELAY = 255

' What a command does to the position registers.
CONST ROBKINDPLAIN = 0
CONST ROBKINDSTEP = 1
CONST ROBKINDUNKNOWN = 2

' Status codes.
CONST ROBOK = 0
CONST ROBREFUSED = 1
CONST ROBSTOPPED = 2
CONST ROBTIMEOUT = 3
CONST ROBBADREPLY = 4
CONST ROBNOTOPEN = 5
CONST ROBMOVING = 6
CONST ROBUNREACHABLE = 7
CONST ROBBADARGUMENT = 8
CONST ROBPOSUNKNOWN = 9
CONST ROBBUSY = 10
CONST ROBNOTHINGTORESUME = 11

TYPE RobotRecord
    FileNum AS INTEGER
    PortName AS STRING * 4
    Arming AS STRING * 1
    Busy AS INTEGER
    Kind AS INTEGER
    Resumable AS INTEGER
    SentAt AS SINGLE
    Allowed AS SINGLE
    PosKnown AS INTEGER
    InputByte AS INTEGER
    LastKey AS INTEGER
    LoadOz AS SINGLE
    LastSpeed AS INTEGER
END TYPE

DIM SHARED Robot AS RobotRecord
' Registers as we believe them, where the move in flight will leave them,
' and what the last @READ reported.
DIM SHARED RobotAt AS StepRecord
DIM SHARED RobotTarget AS StepRecord
DIM SHARED RobotRegs AS StepRecord
DIM SHARED RobotPending AS STRING
DIM SHARED RobotCommandText AS STRING
DIM SHARED RobotMessageText AS STRING
'==== LIB/TESTKIT.BAS: module-level code ====

DIM SHARED TestPassed AS INTEGER
DIM SHARED TestFailed AS INTEGER
'==== TESTS/SRC/TROBSTOP.BAS: module-level code ====

CONST ROBOTPORT = "COM2"
CONST LONGMOVE = 1000
CONST STOPKEY = 7
' The second STOP of TROBSTOP.TOML comes at 20 s; the slow close starts
' before it, from 2 in open (742 half-steps) at sp 100 (46 half-steps/s).
CONST CLOSESTARTSECONDS = 17
CONST OPENSTEPS = 742
CONST SLOWCLOSE = 100
CONST FIRMCLOSE = 235

DIM started!

started! = TIMER
CALL Check(RobOpen%(ROBOTPORT) = ROBOK, "open " + ROBOTPORT + ": " + RobMessage$)
CALL Check(RobReset% = ROBOK, "@RESET: " + RobMessage$)
TestStopAndResume
TestStopDuringClose started!
RobClose
TestSummary
'==== LIB/KINEMAT.BAS: SUBs and FUNCTIONs ====

' The angle of the point (x#, y#) from +X, -pi to pi.  ATN(y / x) alone, as
' the listing uses it, cannot tell a point behind the robot from one in
' front of it, so the base check could never fire.
FUNCTION KinAtan2# (y#, x#)
    IF x# > 0 THEN
        KinAtan2# = ATN(y# / x#)
    ELSEIF x# < 0 THEN
        IF y# < 0 THEN
            KinAtan2# = ATN(y# / x#) - KINPI
        ELSE
            KinAtan2# = ATN(y# / x#) + KINPI
        END IF
    ELSE
        KinAtan2# = SGN(y#) * KINPI / 2
    END IF
END FUNCTION

' The backward solution (Table B-3): the registers that put the hand at
' pose.  Returns KINOK and fills steps, or the first range check that fails
' (steps then unchanged; KinDetail$ says why, with the value).
FUNCTION KinBackward% (pose AS PoseRecord, rollFrame%, steps AS StepRecord)
    DIM x#, y#, z#, p#, r#, armRoll#, t1#, t2#, t3#, t4#, t5#
    DIM rr#, ro#, zo#, beta#, alpha#, a#, bend#
    x# = pose.X
    y# = pose.Y
    z# = pose.Z
    p# = pose.Pitch / KINDEGPERRAD
    r# = pose.Roll / KINDEGPERRAD

    t1# = KinAtan2#(y#, x#)
    IF ABS(t1#) > KINBASELIMIT / KINDEGPERRAD THEN
        KinBackward% = KinFail%(KINBASERANGE, t1# * KINDEGPERRAD)
        EXIT FUNCTION
    END IF
    rr# = SQR(x# * x# + y# * y#)
    IF rr# < KINNEARRADIUS AND z# < KINNEARHEIGHT THEN
        KinBackward% = KinFail%(KINTOOCLOSE, rr#)
        EXIT FUNCTION
    END IF
    IF rr# > KINMAXREACH THEN
        KinBackward% = KinFail%(KINREACHRANGE, rr#)
        EXIT FUNCTION
    END IF
    ' ro#, zo#: the wrist relative to the shoulder, in the arm's plane.
    ro# = rr# - KINHANDLENGTH * COS(p#)
    ' As in the listing (which says it may be relaxed): only a hand pitched
    ' below straight down, low and to the side, can strike the base.
    IF x# < KINBASECLEARX AND z# < KINBASECLEARZ AND ro# < KINBASECLEARWRIST THEN
        IF p# < KINBASECLEARPITCH / KINDEGPERRAD THEN
            KinBackward% = KinFail%(KINHITSBASE, ro#)
            EXIT FUNCTION
        END IF
    END IF
    zo# = z# - KINHANDLENGTH * SIN(p#) - KINSHOULDERHEIGHT
    beta# = KinAtan2#(zo#, ro#)
    a# = 4 * KINARMLENGTH * KINARMLENGTH / (ro# * ro# + zo# * zo#) - 1
    IF a# < 0 THEN
        KinBackward% = KinFail%(KINARMREACH, SQR(ro# * ro# + zo# * zo#))
        EXIT FUNCTION
    END IF
    alpha# = ATN(SQR(a#))
    t2# = alpha# + beta#
    t3# = beta# - alpha#
    IF t2# > KINSHOULDERMAX / KINDEGPERRAD OR t2# < KINSHOULDERMIN / KINDEGPERRAD THEN
        KinBackward% = KinFail%(KINSHOULDERRANGE, t2# * KINDEGPERRAD)
        EXIT FUNCTION
    END IF
    bend# = t2# - t3#
    IF bend# < 0 OR bend# > KINELBOWMAX / KINDEGPERRAD THEN
        KinBackward% = KinFail%(KINELBOWRANGE, bend# * KINDEGPERRAD)
        EXIT FUNCTION
    END IF

    ' The wrist limits hold for the roll the wrist really makes, which is
    ' the arm-frame roll (the listing tests the roll as typed, the same
    ' thing when R1 = 0).
    armRoll# = r# + rollFrame% * t1#
    IF ABS(armRoll#) > KINHALFTURN / KINDEGPERRAD THEN
        IF p# > (KINWRISTBEND / KINDEGPERRAD + t3#) - (armRoll# + KINHALFTURN / KINDEGPERRAD) OR p# < (-KINWRISTBEND / KINDEGPERRAD + t3#) + (armRoll# - KINHALFTURN / KINDEGPERRAD) THEN
            KinBackward% = KinFail%(KINPITCHRANGE, p# * KINDEGPERRAD)
            EXIT FUNCTION
        END IF
    END IF
    IF p# > KINWRISTBEND / KINDEGPERRAD + t3# OR p# < -KINWRISTBEND / KINDEGPERRAD + t3# THEN
        KinBackward% = KinFail%(KINPITCHRANGE, p# * KINDEGPERRAD)
        EXIT FUNCTION
    END IF
    IF armRoll# > KINROLLLIMIT / KINDEGPERRAD - ABS(p# - t3#) OR armRoll# < -KINROLLLIMIT / KINDEGPERRAD + ABS(p# - t3#) THEN
        KinBackward% = KinFail%(KINROLLRANGE, armRoll# * KINDEGPERRAD)
        EXIT FUNCTION
    END IF
    IF pose.Grip < 0 OR pose.Grip > KINMAXOPENING THEN
        KinBackward% = KinFail%(KINHANDRANGE, CDBL(pose.Grip))
        EXIT FUNCTION
    END IF

    t4# = p# - armRoll#
    t5# = p# + armRoll#
    steps.J1 = KinRound&(KINSTEPSBASE * t1#) - KINHOMEBASE
    steps.J2 = KinRound&(KINSTEPSSHOULDER * t2#) - KINHOMESHOULDER
    steps.J3 = KinRound&(KINSTEPSELBOW * t3#) - KINHOMEELBOW
    steps.J4 = KinRound&(KINSTEPSWRIST * t4#) - KINHOMEWRIST
    steps.J5 = KinRound&(KINSTEPSWRIST * t5#) - KINHOMEWRIST
    steps.J6 = steps.J3 + KinRound&(KINSTEPSHAND * pose.Grip)
    KinLastCode = KINOK
    KinBackward% = KINOK
END FUNCTION

' Converts Cartesian coordinates to shell coordinates about the shoulder.
SUB KinCartesianToShell (x!, y!, z!, azimuth!, elevation!, radius!)
    DIM across#, up#
    across# = SQR(CDBL(x!) * x! + CDBL(y!) * y!)
    up# = z! - KINSHOULDERHEIGHT
    azimuth! = KinAtan2#(CDBL(y!), CDBL(x!)) * KINDEGPERRAD
    elevation! = KinAtan2#(up#, across#) * KINDEGPERRAD
    radius! = SQR(across# * across# + up# * up#)
END SUB

' Why the last KinBackward% refused, with the offending value.
FUNCTION KinDetail$ ()
    DIM unit$
    SELECT CASE KinLastCode
        CASE KINOK
            KinDetail$ = KinReason$(KINOK)
            EXIT FUNCTION
        CASE KINTOOCLOSE, KINREACHRANGE, KINHITSBASE, KINARMREACH, KINHANDRANGE
            unit$ = " in"
        CASE ELSE
            unit$ = " degrees"
    END SELECT
    KinDetail$ = KinReason$(KinLastCode) + " (" + LTRIM$(STR$(INT(KinLastValue * 10 + .5) / 10)) + unit$ + ")"
END FUNCTION

' Records a refusal for KinDetail$ and returns its code.
FUNCTION KinFail% (code%, value#)
    KinLastCode = code%
    KinLastValue = value#
    KinFail% = code%
END FUNCTION

' The forward solution (equations 1-6): where registers steps put the hand.
SUB KinForward (steps AS StepRecord, rollFrame%, pose AS PoseRecord)
    DIM t1#, t2#, t3#, t4#, t5#, p#, rr#
    t1# = (steps.J1 + KINHOMEBASE) / KINSTEPSBASE
    t2# = (steps.J2 + KINHOMESHOULDER) / KINSTEPSSHOULDER
    t3# = (steps.J3 + KINHOMEELBOW) / KINSTEPSELBOW
    t4# = (steps.J4 + KINHOMEWRIST) / KINSTEPSWRIST
    t5# = (steps.J5 + KINHOMEWRIST) / KINSTEPSWRIST
    p# = (t5# + t4#) / 2
    rr# = KINARMLENGTH * COS(t2#) + KINARMLENGTH * COS(t3#) + KINHANDLENGTH * COS(p#)
    pose.X = rr# * COS(t1#)
    pose.Y = rr# * SIN(t1#)
    pose.Z = KINARMLENGTH * SIN(t2#) + KINARMLENGTH * SIN(t3#) + KINHANDLENGTH * SIN(p#) + KINSHOULDERHEIGHT
    pose.Pitch = p# * KINDEGPERRAD
    pose.Roll = ((t5# - t4#) / 2 - rollFrame% * t1#) * KINDEGPERRAD
    pose.Grip = (steps.J6 - steps.J3) / KINSTEPSHAND
END SUB

' The text for a KinBackward% result, ready to print.
FUNCTION KinReason$ (code%)
    SELECT CASE code%
        CASE KINOK
            KinReason$ = "Pose can be reached"
        CASE KINBASERANGE
            KinReason$ = "Base out of range"
        CASE KINTOOCLOSE
            KinReason$ = "Hand too close to body"
        CASE KINREACHRANGE
            KinReason$ = "Reach out of range"
        CASE KINHITSBASE
            KinReason$ = "Hand interference with base"
        CASE KINARMREACH
            KinReason$ = "Reach out of range for shoulder and elbow"
        CASE KINSHOULDERRANGE
            KinReason$ = "Shoulder out of range"
        CASE KINELBOWRANGE
            KinReason$ = "Elbow out of range"
        CASE KINPITCHRANGE
            KinReason$ = "Pitch out of range"
        CASE KINROLLRANGE
            KinReason$ = "Roll out of range"
        CASE KINHANDRANGE
            KinReason$ = "Hand cannot open that wide (0 to 3 in)"
        CASE ELSE
            KinReason$ = "Unknown kinematics code" + STR$(code%)
    END SELECT
END FUNCTION

' Rounds to the nearest half-step the way the listing does, INT(x + .5).
FUNCTION KinRound& (x#)
    KinRound& = INT(x# + .5)
END FUNCTION

' Fills a pose record in one call.
SUB KinSetPose (pose AS PoseRecord, x!, y!, z!, pitch!, roll!, grip!)
    pose.X = x!
    pose.Y = y!
    pose.Z = z!
    pose.Pitch = pitch!
    pose.Roll = roll!
    pose.Grip = grip!
END SUB

' Converts shell coordinates about the shoulder to Cartesian coordinates.
SUB KinShellToCartesian (azimuth!, elevation!, radius!, x!, y!, z!)
    DIM az#, el#
    az# = azimuth! / KINDEGPERRAD
    el# = elevation! / KINDEGPERRAD
    x! = radius! * COS(el#) * COS(az#)
    y! = radius! * COS(el#) * SIN(az#)
    z! = KINSHOULDERHEIGHT + radius! * SIN(el#)
END SUB
'==== LIB/SERLINE.BAS: SUBs and FUNCTIONs ====

' Seconds since startTime! (a value of TIMER), correct across midnight,
' when TIMER starts again from 0.
FUNCTION ElapsedSince! (startTime!)
    DIM elapsed!
    elapsed! = TIMER - startTime!
    IF elapsed! < 0 THEN elapsed! = elapsed! + SECONDSPERDAY
    ElapsedSince! = elapsed!
END FUNCTION

' Throw away everything received so far: used before a new command, so a
' late answer to an earlier one cannot be taken for the new answer.
SUB SerDiscard (fileNum%, pending$)
    SerTakeWaiting fileNum%, pending$
    pending$ = ""
END SUB

' Waits up to timeoutSec! for the next line ending in CR.  Returns SEROK
' with the line (without CR, and without any LF a link may add) in
' lineText$, SERTIMEOUT if no complete line came in time, or SERGARBLED
' if more than SERLINEMAX bytes came without a CR.
FUNCTION SerReadLine% (fileNum%, pending$, timeoutSec!, lineText$)
    DIM startTime!, crAt%
    startTime! = TIMER
    lineText$ = ""
    DO
        SerTakeWaiting fileNum%, pending$
        crAt% = INSTR(pending$, CHR$(SERCR))
        IF crAt% > 0 THEN
            lineText$ = LEFT$(pending$, crAt% - 1)
            pending$ = MID$(pending$, crAt% + 1)
            ' An LF that followed the previous line's CR arrives first here.
            DO WHILE LEFT$(lineText$, 1) = CHR$(SERLF)
                lineText$ = MID$(lineText$, 2)
            LOOP
            SerReadLine% = SEROK
            EXIT FUNCTION
        END IF
        IF LEN(pending$) > SERLINEMAX THEN
            pending$ = ""
            SerReadLine% = SERGARBLED
            EXIT FUNCTION
        END IF
    LOOP WHILE ElapsedSince!(startTime!) < timeoutSec!
    SerReadLine% = SERTIMEOUT
END FUNCTION

' Appends to pending$ whatever the port has received, without waiting.
SUB SerTakeWaiting (fileNum%, pending$)
    DIM waiting%
    waiting% = LOC(fileNum%)
    IF waiting% > SERCHUNKMAX THEN waiting% = SERCHUNKMAX
    IF waiting% > 0 THEN pending$ = pending$ + INPUT$(waiting%, #fileNum%)
END SUB
'==== LIB/ROBOTIO.BAS: SUBs and FUNCTIONs ====

' @ARM: changes the character that starts every command.
FUNCTION RobArm% (newArm$)
    DIM status%
    IF LEN(newArm$) <> 1 OR newArm$ = " " THEN
        RobArm% = RobFail%(ROBBADARGUMENT, "@ARM needs one printable character")
        EXIT FUNCTION
    END IF
    status% = RobCommand%("ARM" + newArm$, ROBREPLYSECONDS)
    IF status% = ROBOK THEN Robot.Arming = newArm$
    RobArm% = status%
END FUNCTION

' Waits until the command in flight is acknowledged (or its time is up).
FUNCTION RobAwaitAck% ()
    DIM status%
    DO
        status% = RobPollAck%
    LOOP WHILE status% = ROBMOVING
    RobAwaitAck% = status%
END FUNCTION

' ROBOK when a command may be sent now; ROBNOTOPEN or ROBBUSY (with the
' reason) when not.  Callers that change RobotTarget ask first, so that a
' refused start cannot corrupt the target of the move still in flight.
FUNCTION RobCanSend% ()
    IF Robot.FileNum = 0 THEN
        RobCanSend% = RobFail%(ROBNOTOPEN, "The robot's port is not open (RobOpen% first)")
    ELSEIF Robot.Busy THEN
        RobCanSend% = RobFail%(ROBBUSY, RobotCommandText + " is still running: poll for its acknowledgment first")
    ELSE
        RobCanSend% = ROBOK
    END IF
END FUNCTION

' Moves the hand to pose (KINEMAT's backward solution) and waits.
FUNCTION RobCartesian% (sp%, pose AS PoseRecord, rollFrame%)
    DIM status%
    status% = RobStartCartesian%(sp%, pose, rollFrame%)
    IF status% = ROBOK THEN status% = RobAwaitAck%
    RobCartesian% = status%
END FUNCTION

' Closes the port.  Anything still in flight is abandoned.
SUB RobClose
    IF Robot.FileNum <> 0 THEN CLOSE #Robot.FileNum
    Robot.FileNum = 0
    Robot.Busy = 0
    Robot.PosKnown = 0
END SUB

' @CLOSE: closes the hand until the grip switch closes, then reads the
' registers, since nobody can know beforehand how far it went.
FUNCTION RobCloseHand% (sp%)
    DIM status%
    IF sp% < 0 OR sp% > ROBMAXSPEED THEN
        RobCloseHand% = RobFail%(ROBBADARGUMENT, "@CLOSE speed must be 0 to" + STR$(ROBMAXSPEED))
        EXIT FUNCTION
    END IF
    status% = RobStart%("CLOSE" + STR$(sp%), ROBMOVESLACK * ROBHANDTRAVEL / RobStepRate!(sp%) + ROBREPLYSECONDS, ROBKINDUNKNOWN)
    IF status% = ROBOK THEN status% = RobAwaitAck%
    IF status% = ROBOK THEN status% = RobRead%
    RobCloseHand% = status%
END FUNCTION

' Sends any command (text without the arming character) and waits for its
' acknowledgment.  The wrappers below are built on it; use it directly only
' for commands they do not cover.
FUNCTION RobCommand% (text$, allowedSec!)
    DIM status%
    status% = RobStart%(text$, allowedSec!, ROBKINDPLAIN)
    IF status% = ROBOK THEN status% = RobAwaitAck%
    RobCommand% = status%
END FUNCTION

' @DELAY: 0.5 ms times n% between the characters the robot sends.
FUNCTION RobDelay% (n%)
    IF n% < 0 OR n% > ROBMAXDELAY THEN
        RobDelay% = RobFail%(ROBBADARGUMENT, "@DELAY must be 0 to" + STR$(ROBMAXDELAY))
        EXIT FUNCTION
    END IF
    RobDelay% = RobCommand%("DELAY" + STR$(n%), ROBREPLYSECONDS)
END FUNCTION

' Records why a call failed and returns its code.
FUNCTION RobFail% (code%, text$)
    RobotMessageText = text$
    RobFail% = code%
END FUNCTION

' True when text$ is an optionally signed decimal integer of at most
' ROBMAXNUMBERLENGTH characters.
FUNCTION RobIsInteger% (text$)
    DIM i%, digits$
    digits$ = text$
    IF LEFT$(digits$, 1) = "-" THEN digits$ = MID$(digits$, 2)
    RobIsInteger% = 0
    IF digits$ = "" OR LEN(text$) > ROBMAXNUMBERLENGTH THEN EXIT FUNCTION
    FOR i% = 1 TO LEN(digits$)
        IF INSTR("0123456789", MID$(digits$, i%, 1)) = 0 THEN EXIT FUNCTION
    NEXT i%
    RobIsInteger% = -1
END FUNCTION

' A joint's no-slip half-steps per second with the load carried: from the
' no-load towards the full-load figure of the table, falling with the load
' the way Appendix A's figures fall (ROBHALFLOADDROP at half load, the
' rest of the drop over the second half).
FUNCTION RobJointRate! (noLoadRadPerSec!, fullLoadRadPerSec!, stepsPerRad!)
    DIM share!, drop!
    share! = Robot.LoadOz / ROBFULLLOAD
    IF share! <= .5 THEN
        drop! = 2 * ROBHALFLOADDROP * share!
    ELSE
        drop! = ROBHALFLOADDROP + (1 - ROBHALFLOADDROP) * (share! - .5) / .5
    END IF
    RobJointRate! = (noLoadRadPerSec! - (noLoadRadPerSec! - fullLoadRadPerSec!) * drop!) * ABS(stepsPerRad!)
END FUNCTION

' Lowers rate! to a joint's no-slip rate when that joint moves.
SUB RobLimitRate (rate!, moving%, noLoadRadPerSec!, fullLoadRadPerSec!, stepsPerRad!)
    DIM jointRate!
    IF NOT moving% THEN EXIT SUB
    jointRate! = RobJointRate!(noLoadRadPerSec!, fullLoadRadPerSec!, stepsPerRad!)
    IF jointRate! < rate! THEN rate! = jointRate!
END SUB

' Why the last call failed (or what it did), in words.
FUNCTION RobMessage$ ()
    RobMessage$ = RobotMessageText
END FUNCTION

' The most half-steps any motor makes in moveSteps.
FUNCTION RobLongestSteps& (moveSteps AS StepRecord)
    DIM longest&
    longest& = ABS(moveSteps.J1)
    IF ABS(moveSteps.J2) > longest& THEN longest& = ABS(moveSteps.J2)
    IF ABS(moveSteps.J3) > longest& THEN longest& = ABS(moveSteps.J3)
    IF ABS(moveSteps.J4) > longest& THEN longest& = ABS(moveSteps.J4)
    IF ABS(moveSteps.J5) > longest& THEN longest& = ABS(moveSteps.J5)
    IF ABS(moveSteps.J6) > longest& THEN longest& = ABS(moveSteps.J6)
    RobLongestSteps& = longest&
END FUNCTION

' Seconds a move takes at speed sp% if every motor turns at that rate:
' the longest motor's count decides.
FUNCTION RobMoveSeconds! (sp%, moveSteps AS StepRecord)
    RobMoveSeconds! = RobLongestSteps&(moveSteps) / RobStepRate!(sp%)
END FUNCTION

' Moves to absolute registers target and waits.
FUNCTION RobMoveTo% (sp%, target AS StepRecord)
    DIM status%
    status% = RobStartMoveTo%(sp%, target)
    IF status% = ROBOK THEN status% = RobAwaitAck%
    RobMoveTo% = status%
END FUNCTION

' The motors' no-slip rate for the load in the hand (Appendix A),
' straight lines between its three figures.
FUNCTION RobNoSlipRate! ()
    DIM oz!
    oz! = Robot.LoadOz
    IF oz! <= ROBHALFLOAD THEN
        RobNoSlipRate! = ROBNOSLIPEMPTY + (ROBNOSLIPHALF - ROBNOSLIPEMPTY) * oz! / ROBHALFLOAD
    ELSE
        RobNoSlipRate! = ROBNOSLIPHALF + (ROBNOSLIPFULL - ROBNOSLIPHALF) * (oz! - ROBHALFLOAD) / (ROBFULLLOAD - ROBHALFLOAD)
    END IF
END FUNCTION

' Opens portName$ ("COM1" or "COM2") at 9600 baud, 8 data bits, no parity,
' 1 stop bit.  The registers are not known until RobRead% or RobReset%.
' (A PC without that port stops with QBasic's "Device unavailable"; the
' main program may trap it with ON ERROR.)
FUNCTION RobOpen% (portName$)
    DIM port$
    port$ = UCASE$(LTRIM$(RTRIM$(portName$)))
    IF port$ <> "COM1" AND port$ <> "COM2" THEN
        RobOpen% = RobFail%(ROBBADARGUMENT, "The robot's port must be COM1 or COM2, not " + portName$)
        EXIT FUNCTION
    END IF
    RobClose
    Robot.FileNum = FREEFILE
    OPEN port$ + ROBLINESETTINGS FOR RANDOM AS #Robot.FileNum
    Robot.PortName = port$
    Robot.Arming = "@"
    Robot.Busy = 0
    Robot.PosKnown = 0
    RobotPending = ""
    RobOpen% = RobFail%(ROBOK, "Port " + port$ + " open")
END FUNCTION

' Takes @READ's report "K1,K2,K3,K4,K5,K6,I" apart.
FUNCTION RobParseRead% (report$)
    DIM values&(1 TO ROBREADFIELDS), fieldNo%, start%, comma%, item$
    start% = 1
    FOR fieldNo% = 1 TO ROBREADFIELDS
        comma% = INSTR(start%, report$, ",")
        IF fieldNo% < ROBREADFIELDS THEN
            IF comma% = 0 THEN
                RobParseRead% = RobFail%(ROBBADREPLY, "@READ gave fewer than 7 numbers: " + report$)
                EXIT FUNCTION
            END IF
            item$ = MID$(report$, start%, comma% - start%)
            start% = comma% + 1
        ELSE
            IF comma% > 0 THEN
                RobParseRead% = RobFail%(ROBBADREPLY, "@READ gave more than 7 numbers: " + report$)
                EXIT FUNCTION
            END IF
            item$ = MID$(report$, start%)
        END IF
        item$ = LTRIM$(RTRIM$(item$))
        IF NOT RobIsInteger%(item$) THEN
            RobParseRead% = RobFail%(ROBBADREPLY, "@READ gave a field that is not a number: " + report$)
            EXIT FUNCTION
        END IF
        values&(fieldNo%) = VAL(item$)
    NEXT fieldNo%
    RobotRegs.J1 = values&(1)
    RobotRegs.J2 = values&(2)
    RobotRegs.J3 = values&(3)
    RobotRegs.J4 = values&(4)
    RobotRegs.J5 = values&(5)
    RobotRegs.J6 = values&(6)
    Robot.LastKey = values&(7) \ ROBKEYFACTOR
    Robot.InputByte = values&(7) MOD ROBKEYFACTOR
    RobParseRead% = ROBOK
END FUNCTION

' Looks, without waiting, whether the command in flight has been answered.
' ROBMOVING: not yet.  ROBOK: done (for a move, RobotAt is now its target).
' ROBREFUSED: answered 0, nothing moved.  ROBSTOPPED: the pendant's STOP key
' cut the move short; the registers have been read back into RobotAt, and
' RobResume% makes up the difference.  ROBTIMEOUT: no answer in time.
FUNCTION RobPollAck% ()
    DIM reply$, status%, kind%
    IF NOT Robot.Busy THEN
        RobPollAck% = ROBOK
        EXIT FUNCTION
    END IF
    SerTakeWaiting Robot.FileNum, RobotPending
    IF INSTR(RobotPending, CHR$(SERCR)) = 0 THEN
        IF ElapsedSince!(Robot.SentAt) < Robot.Allowed THEN
            RobPollAck% = ROBMOVING
            EXIT FUNCTION
        END IF
    END IF
    kind% = Robot.Kind
    Robot.Busy = 0
    status% = SerReadLine%(Robot.FileNum, RobotPending, 0, reply$)
    IF status% = SERGARBLED THEN
        Robot.PosKnown = 0
        RobPollAck% = RobFail%(ROBBADREPLY, "The robot on " + Robot.PortName + " sent a long stream without a CR after " + RobotCommandText + ": is it set to 9600 baud?")
        EXIT FUNCTION
    END IF
    IF status% <> SEROK THEN
        Robot.PosKnown = 0
        RobPollAck% = RobFail%(ROBTIMEOUT, "No answer from the robot on " + Robot.PortName + " within" + STR$(INT(Robot.Allowed + .5)) + " s to " + RobotCommandText + ": is it switched on, at 9600 baud, and cabled to " + Robot.PortName + "?")
        EXIT FUNCTION
    END IF
    SELECT CASE LTRIM$(RTRIM$(reply$))
        CASE LTRIM$(STR$(ROBACKDONE))
            IF kind% = ROBKINDSTEP AND Robot.PosKnown THEN RobotAt = RobotTarget
            IF kind% = ROBKINDUNKNOWN THEN Robot.PosKnown = 0
            RobPollAck% = RobFail%(ROBOK, RobotCommandText + " done")
        CASE LTRIM$(STR$(ROBACKREFUSED))
            RobPollAck% = RobFail%(ROBREFUSED, "The robot refused " + RobotCommandText + " (answer 0: syntax error; nothing moved)")
        CASE LTRIM$(STR$(ROBACKSTOPPED))
            Robot.PosKnown = 0
            status% = RobRead%
            ' Only a @STEP has a target to make up; a stopped @CLOSE is
            ' simply given again.
            Robot.Resumable = (kind% = ROBKINDSTEP AND status% = ROBOK)
            IF status% = ROBOK THEN
                RobPollAck% = RobFail%(ROBSTOPPED, "STOP pressed on the pendant during the move; position read back")
            ELSE
                RobPollAck% = RobFail%(ROBSTOPPED, "STOP pressed on the pendant during the move, and then: " + RobMessage$)
            END IF
        CASE ELSE
            Robot.PosKnown = 0
            RobPollAck% = RobFail%(ROBBADREPLY, "The robot answered " + CHR$(34) + reply$ + CHR$(34) + " to " + RobotCommandText + ", which is no acknowledgment")
    END SELECT
END FUNCTION

' @QDUMP: saves the controller's stored program to the disk file fileName$,
' one step per line as the robot sends it, for RobQWrite% to load back.
FUNCTION RobQDump% (fileName$)
    DIM status%, lineText$, fileNum%, count%
    status% = RobCommand%("QDUMP", ROBREPLYSECONDS)
    IF status% <> ROBOK THEN
        RobQDump% = status%
        EXIT FUNCTION
    END IF
    fileNum% = FREEFILE
    OPEN fileName$ FOR OUTPUT AS #fileNum%
    ' The dump has 53 or 126 steps depending on the memory fitted; it is
    ' over when the line has been quiet for a while.
    DO WHILE SerReadLine%(Robot.FileNum, RobotPending, ROBDUMPQUIETSECONDS, lineText$) = SEROK
        PRINT #fileNum%, lineText$
        count% = count% + 1
    LOOP
    CLOSE #fileNum%
    IF count% = 0 THEN
        RobQDump% = RobFail%(ROBBADREPLY, "@QDUMP was acknowledged but no program steps followed")
    ELSE
        RobQDump% = RobFail%(ROBOK, "Saved" + STR$(count%) + " program steps to " + fileName$)
    END IF
END FUNCTION

' @QWRITE: stores one program step, its eight values as @QDUMP gave them.
FUNCTION RobQWrite% (stepValues$)
    RobQWrite% = RobCommand%("QWRITE " + stepValues$, ROBREPLYSECONDS)
END FUNCTION

' @READ: the six position registers into RobotRegs and RobotAt (now known),
' the input byte and the last pendant key into Robot.
FUNCTION RobRead% ()
    DIM status%, report$
    status% = RobCommand%("READ", ROBREPLYSECONDS)
    IF status% <> ROBOK THEN
        RobRead% = status%
        EXIT FUNCTION
    END IF
    IF SerReadLine%(Robot.FileNum, RobotPending, ROBREPLYSECONDS, report$) <> SEROK THEN
        RobRead% = RobFail%(ROBTIMEOUT, "The robot acknowledged @READ but sent no registers")
        EXIT FUNCTION
    END IF
    status% = RobParseRead%(report$)
    IF status% = ROBOK THEN
        RobotAt = RobotRegs
        Robot.PosKnown = -1
        status% = RobFail%(ROBOK, "Registers read")
    END IF
    RobRead% = status%
END FUNCTION

' @RESET: zeroes the registers here, making this the home pose, and turns
' the motors' current off.
FUNCTION RobReset% ()
    DIM status%
    status% = RobCommand%("RESET", ROBREPLYSECONDS)
    ' The registers count from here now, so an old target means nothing.
    Robot.Resumable = 0
    IF status% = ROBOK THEN
        RobotAt.J1 = 0
        RobotAt.J2 = 0
        RobotAt.J3 = 0
        RobotAt.J4 = 0
        RobotAt.J5 = 0
        RobotAt.J6 = 0
        Robot.PosKnown = -1
    END IF
    RobReset% = status%
END FUNCTION

' After ROBSTOPPED: makes up the difference between where the arm stopped
' and where the interrupted @STEP was going.  ROBNOTHINGTORESUME when the
' last move was not a stopped @STEP (or the arm has moved or been reset
' since): there is no target left that could safely be gone to.
FUNCTION RobResume% (sp%)
    IF NOT Robot.Resumable THEN
        RobResume% = RobFail%(ROBNOTHINGTORESUME, "No stopped @STEP to make up: give the interrupted command again")
        EXIT FUNCTION
    END IF
    RobResume% = RobMoveTo%(sp%, RobotTarget)
END FUNCTION

' @RUN: runs the controller's stored program from step stepNumber%.  The
' robot answers before it moves, so the position is unknown afterwards:
' call RobRead% once the program has finished.
FUNCTION RobRun% (stepNumber%)
    DIM status%
    IF stepNumber% < 0 THEN
        RobRun% = RobFail%(ROBBADARGUMENT, "@RUN needs a step number of 0 or more")
        EXIT FUNCTION
    END IF
    status% = RobStart%("RUN" + STR$(stepNumber%), ROBREPLYSECONDS, ROBKINDUNKNOWN)
    IF status% = ROBOK THEN status% = RobAwaitAck%
    RobRun% = status%
END FUNCTION

' The fastest speed code that keeps every motor moving in moveSteps under
' its no-slip rate for the load carried (see RobSetLoad%): Appendix A's
' 400 half-steps/s for all, its load figures for the shoulder, and the
' joint table's speeds for each joint.  A base sweep with 8 oz in the hand
' may so run at twice the speed of a lift.
FUNCTION RobSafeSpeed% (moveSteps AS StepRecord)
    DIM rate!, sp%
    rate! = ROBNOSLIPEMPTY
    IF moveSteps.J2 <> 0 THEN rate! = RobNoSlipRate!
    RobLimitRate rate!, moveSteps.J1 <> 0, ROBBASENOLOAD, ROBBASEFULLLOAD, KINSTEPSBASE
    RobLimitRate rate!, moveSteps.J2 <> 0, ROBSHOULDERNOLOAD, ROBSHOULDERFULLLOAD, KINSTEPSSHOULDER
    RobLimitRate rate!, moveSteps.J3 <> 0, ROBELBOWNOLOAD, ROBELBOWFULLLOAD, KINSTEPSELBOW
    RobLimitRate rate!, moveSteps.J4 <> 0 OR moveSteps.J5 <> 0, ROBWRISTNOLOAD, ROBWRISTFULLLOAD, KINSTEPSWRIST
    ' The formula's rate rises with sp, so take the largest sp whose rate
    ' is still within the limit.
    sp% = INT(ROBSPEEDBASE - ROBCLOCKHZ / (CSNG(ROBCLOCKDIVIDER) * rate!))
    IF sp% > ROBMAXSPEED THEN sp% = ROBMAXSPEED
    IF sp% < 0 THEN sp% = 0
    RobSafeSpeed% = sp%
END FUNCTION

' The load in the hand, 0 to 16 ounces, for RobSafeSpeed%.
FUNCTION RobSetLoad% (ounces!)
    IF ounces! < 0 OR ounces! > ROBFULLLOAD THEN
        RobSetLoad% = RobFail%(ROBBADARGUMENT, "The arm is rated for 0 to 16 oz in the hand")
        EXIT FUNCTION
    END IF
    Robot.LoadOz = ounces!
    RobSetLoad% = ROBOK
END FUNCTION

' Sets the nine user outputs (Table A-2) with a @STEP that moves nothing.
FUNCTION RobSetOutputs% (bits%)
    DIM status%
    IF bits% < 0 OR bits% > ROBMAXOUTPUTS THEN
        RobSetOutputs% = RobFail%(ROBBADARGUMENT, "Outputs must be 0 to" + STR$(ROBMAXOUTPUTS))
        EXIT FUNCTION
    END IF
    status% = RobCanSend%
    IF status% <> ROBOK THEN
        RobSetOutputs% = status%
        EXIT FUNCTION
    END IF
    RobotTarget = RobotAt
    status% = RobStart%("STEP" + STR$(ROBMAXSPEED) + ",0,0,0,0,0,0," + LTRIM$(STR$(bits%)), ROBREPLYSECONDS, ROBKINDSTEP)
    IF status% = ROBOK THEN status% = RobAwaitAck%
    RobSetOutputs% = status%
END FUNCTION

' Sends a command (text without the arming character) and returns at once;
' its acknowledgment is collected by RobPollAck% or RobAwaitAck%.
' allowedSec!: how long the answer may take.  kind%: what the command does
' to the registers (ROBKINDxxx).
FUNCTION RobStart% (text$, allowedSec!, kind%)
    DIM status%
    status% = RobCanSend%
    IF status% <> ROBOK THEN
        RobStart% = status%
        EXIT FUNCTION
    END IF
    ' A late answer to a command that timed out must not be taken for this
    ' command's answer.
    SerDiscard Robot.FileNum, RobotPending
    RobotCommandText = CHR$(34) + Robot.Arming + text$ + CHR$(34)
    ' Anything that moves the arm makes an interrupted move's target stale.
    IF kind% <> ROBKINDPLAIN THEN Robot.Resumable = 0
    PRINT #Robot.FileNum, Robot.Arming + text$; CHR$(SERCR);
    Robot.SentAt = TIMER
    Robot.Allowed = allowedSec!
    Robot.Kind = kind%
    Robot.Busy = -1
    RobStart% = ROBOK
END FUNCTION

' Starts the move of the hand to pose and returns at once (RobPollAck%).
FUNCTION RobStartCartesian% (sp%, pose AS PoseRecord, rollFrame%)
    DIM target AS StepRecord, code%
    code% = KinBackward%(pose, rollFrame%, target)
    IF code% <> KINOK THEN
        RobStartCartesian% = RobFail%(ROBUNREACHABLE, KinDetail$)
        EXIT FUNCTION
    END IF
    RobStartCartesian% = RobStartMoveTo%(sp%, target)
END FUNCTION

' Starts a move to absolute registers target and returns at once.  Moving
' each motor by target minus where it is keeps the elbow-hand coupling
' right: KINEMAT's target already has J6 = E + G.
FUNCTION RobStartMoveTo% (sp%, target AS StepRecord)
    DIM moveSteps AS StepRecord
    IF NOT Robot.PosKnown THEN
        RobStartMoveTo% = RobFail%(ROBPOSUNKNOWN, "Where the arm is is not known: RobRead% or RobReset% first")
        EXIT FUNCTION
    END IF
    moveSteps.J1 = target.J1 - RobotAt.J1
    moveSteps.J2 = target.J2 - RobotAt.J2
    moveSteps.J3 = target.J3 - RobotAt.J3
    moveSteps.J4 = target.J4 - RobotAt.J4
    moveSteps.J5 = target.J5 - RobotAt.J5
    moveSteps.J6 = target.J6 - RobotAt.J6
    RobStartMoveTo% = RobStartStep%(sp%, moveSteps)
END FUNCTION

' @STEP: starts moving each motor by moveSteps half-steps and returns at
' once.  sp% = ROBAUTOSPEED picks RobSafeSpeed%.
FUNCTION RobStartStep% (sp%, moveSteps AS StepRecord)
    DIM speed%, status%
    status% = RobCanSend%
    IF status% <> ROBOK THEN
        RobStartStep% = status%
        EXIT FUNCTION
    END IF
    speed% = sp%
    IF speed% = ROBAUTOSPEED THEN speed% = RobSafeSpeed%(moveSteps)
    IF speed% < 0 OR speed% > ROBMAXSPEED THEN
        RobStartStep% = RobFail%(ROBBADARGUMENT, "@STEP speed must be 0 to" + STR$(ROBMAXSPEED))
        EXIT FUNCTION
    END IF
    RobotTarget.J1 = RobotAt.J1 + moveSteps.J1
    RobotTarget.J2 = RobotAt.J2 + moveSteps.J2
    RobotTarget.J3 = RobotAt.J3 + moveSteps.J3
    RobotTarget.J4 = RobotAt.J4 + moveSteps.J4
    RobotTarget.J5 = RobotAt.J5 + moveSteps.J5
    RobotTarget.J6 = RobotAt.J6 + moveSteps.J6
    Robot.LastSpeed = speed%
    RobStartStep% = RobStart%(RobStepText$(speed%, moveSteps), ROBMOVESLACK * RobMoveSeconds!(speed%, moveSteps) + ROBREPLYSECONDS, ROBKINDSTEP)
END FUNCTION

' @STEP and wait: moves each motor by moveSteps half-steps.
FUNCTION RobStep% (sp%, moveSteps AS StepRecord)
    DIM status%
    status% = RobStartStep%(sp%, moveSteps)
    IF status% = ROBOK THEN status% = RobAwaitAck%
    RobStep% = status%
END FUNCTION

' The handout's joint-level move: base, shoulder and elbow half-steps, wrist
' pitch and roll, and hand opening, sent as
' @STEP sp, B, S, E, P-R, P+R, E+G so the hand keeps its opening while the
' elbow turns.
FUNCTION RobStepJoints% (sp%, baseSteps&, shoulderSteps&, elbowSteps&, pitchSteps&, rollSteps&, gripSteps&)
    DIM moveSteps AS StepRecord
    moveSteps.J1 = baseSteps&
    moveSteps.J2 = shoulderSteps&
    moveSteps.J3 = elbowSteps&
    moveSteps.J4 = pitchSteps& - rollSteps&
    moveSteps.J5 = pitchSteps& + rollSteps&
    moveSteps.J6 = elbowSteps& + gripSteps&
    RobStepJoints% = RobStep%(sp%, moveSteps)
END FUNCTION

' Appendix A's formula: half-steps per second at speed code sp%.
FUNCTION RobStepRate! (sp%)
    RobStepRate! = ROBCLOCKHZ / (CSNG(ROBCLOCKDIVIDER) * ABS(sp% - ROBSPEEDBASE))
END FUNCTION

' The @STEP command text, "STEP sp,J1,J2,J3,J4,J5,J6".
FUNCTION RobStepText$ (sp%, moveSteps AS StepRecord)
    DIM text$
    text$ = "STEP" + STR$(sp%)
    text$ = text$ + "," + LTRIM$(STR$(moveSteps.J1)) + "," + LTRIM$(STR$(moveSteps.J2))
    text$ = text$ + "," + LTRIM$(STR$(moveSteps.J3)) + "," + LTRIM$(STR$(moveSteps.J4))
    text$ = text$ + "," + LTRIM$(STR$(moveSteps.J5)) + "," + LTRIM$(STR$(moveSteps.J6))
    RobStepText$ = text$
END FUNCTION

' @SET: hands the arm to the teach pendant (TRAIN mode) until the operator
' presses MODE or REC, for at most allowedSec! seconds; then reads where
' the operator left it.
FUNCTION RobTrain% (sp%, allowedSec!)
    DIM status%
    IF sp% < 0 OR sp% > ROBMAXSPEED THEN
        RobTrain% = RobFail%(ROBBADARGUMENT, "@SET speed must be 0 to" + STR$(ROBMAXSPEED))
        EXIT FUNCTION
    END IF
    status% = RobStart%("SET" + STR$(sp%), allowedSec!, ROBKINDUNKNOWN)
    IF status% = ROBOK THEN status% = RobAwaitAck%
    IF status% = ROBOK THEN status% = RobRead%
    RobTrain% = status%
END FUNCTION

' Where the hand is by the registers we believe in (forward solution);
' ROBPOSUNKNOWN, pose unchanged, when they are not known.
FUNCTION RobWhere% (rollFrame%, pose AS PoseRecord)
    IF NOT Robot.PosKnown THEN
        RobWhere% = RobFail%(ROBPOSUNKNOWN, "Where the arm is is not known: RobRead% or RobReset% first")
        EXIT FUNCTION
    END IF
    KinForward RobotAt, rollFrame%, pose
    RobWhere% = ROBOK
END FUNCTION
'==== LIB/TESTKIT.BAS: SUBs and FUNCTIONs ====

' Counts a check; prints what$ when ok% is false.
SUB Check (ok%, what$)
    IF ok% THEN
        TestPassed = TestPassed + 1
    ELSE
        TestFailed = TestFailed + 1
        PRINT "FAIL: "; what$
    END IF
END SUB

' A check that actual# lies within tolerance# of expected#.
SUB CheckNear (actual#, expected#, tolerance#, what$)
    IF ABS(actual# - expected#) <= tolerance# THEN
        TestPassed = TestPassed + 1
    ELSE
        TestFailed = TestFailed + 1
        PRINT "FAIL: "; what$; ": got"; actual#; "expected"; expected#; "+/-"; tolerance#
    END IF
END SUB

' The summary line, then the end of the program.
SUB TestSummary
    PRINT LTRIM$(STR$(TestPassed)) + " passed, " + LTRIM$(STR$(TestFailed)) + " failed"
    SYSTEM
END SUB
'==== TESTS/SRC/TROBSTOP.BAS: SUBs and FUNCTIONs ====

SUB TestStopAndResume
    DIM moveSteps AS StepRecord, status%
    moveSteps.J1 = LONGMOVE
    status% = RobStep%(200, moveSteps)
    CALL Check(status% = ROBSTOPPED, "STOP reported (status" + STR$(status%) + "): " + RobMessage$)
    CALL Check(Robot.PosKnown, "registers read back after the STOP")
    PRINT "stopped at J1 ="; RobotAt.J1
    CALL Check(RobotAt.J1 > 0 AND RobotAt.J1 < LONGMOVE, "the arm stopped part way")
    CALL Check(Robot.LastKey = STOPKEY, "@READ reports the STOP key, got" + STR$(Robot.LastKey))
    CALL Check(RobRead% = ROBOK AND RobotRegs.J1 = RobotAt.J1, "a @READ in between changes nothing: " + RobMessage$)
    CALL Check(RobResume%(200) = ROBOK, "make up the difference: " + RobMessage$)
    CALL Check(RobResume%(200) = ROBNOTHINGTORESUME, "nothing left to make up: " + RobMessage$)
    CALL Check(RobRead% = ROBOK, "@READ after resuming: " + RobMessage$)
    CALL Check(RobotRegs.J1 = LONGMOVE, "arrived after resuming, J1 =" + STR$(RobotRegs.J1))
END SUB

' A stopped @CLOSE leaves the hand part way; it has no target to make up,
' so the library refuses to resume and the close is simply given again.
SUB TestStopDuringClose (started!)
    DIM status%
    CALL Check(RobStepJoints%(ROBAUTOSPEED, 0, 0, 0, 0, 0, OPENSTEPS) = ROBOK, "open the hand 2 in: " + RobMessage$)
    DO WHILE ElapsedSince!(started!) < CLOSESTARTSECONDS
        SLEEP 1
    LOOP
    status% = RobCloseHand%(SLOWCLOSE)
    CALL Check(status% = ROBSTOPPED, "STOP during @CLOSE reported (status" + STR$(status%) + "): " + RobMessage$)
    CALL Check(Robot.PosKnown, "registers read back after the stopped @CLOSE")
    PRINT "hand stopped"; RobotAt.J6 - RobotAt.J3; "half-steps open"
    CALL Check(RobotAt.J6 - RobotAt.J3 > 0 AND RobotAt.J6 - RobotAt.J3 < OPENSTEPS, "the hand stopped part way")
    CALL Check(RobResume%(ROBAUTOSPEED) = ROBNOTHINGTORESUME, "no target to make up after @CLOSE: " + RobMessage$)
    CALL Check(RobCloseHand%(FIRMCLOSE) = ROBOK, "the close given again: " + RobMessage$)
    CALL Check((Robot.InputByte AND 1) = 1, "grip switch closed")
END SUB
