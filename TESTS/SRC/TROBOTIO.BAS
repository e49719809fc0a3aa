' TROBOTIO.BAS - unit tests of LIB/ROBOTIO.BAS against the emulated robot.
'
' Uses: ROBOTIO, TESTKIT
'
' Run by "python -m labrun basic-tests" with COM2 wired to the bench's
' TeachMover.  Convention: a scenario file TESTS/<NAME>.TOML beside a test
' sets the bench for it; with none (as here) the default bench is used.
' Prints one line per failed check and a few informative lines, then
' "N passed, N failed"; ends with status 0 when all passed, 1 otherwise.
' (STOP mid-move is TROBSTOP.BAS; no robot at all is TROBNONE.BAS.)

DECLARE SUB TestAcknowledgments ()
DECLARE SUB TestCartesian ()
DECLARE SUB TestCommands ()
DECLARE SUB TestMoves ()
DECLARE SUB TestPolling ()
DECLARE SUB TestReadParsing ()
DECLARE SUB TestSpeeds ()

CONST ROBOTPORT = "COM2"

TestSpeeds
TestReadParsing
CALL Check(RobOpen%(ROBOTPORT) = ROBOK, "open " + ROBOTPORT + ": " + RobMessage$)
CALL Check(RobRead% = ROBOK, "first @READ: " + RobMessage$)
PRINT "registers at start:"; RobotAt.J1; RobotAt.J2; RobotAt.J3; RobotAt.J4; RobotAt.J5; RobotAt.J6
CALL Check(RobReset% = ROBOK, "@RESET: " + RobMessage$)
TestAcknowledgments
TestMoves
TestPolling
TestCartesian
TestCommands
RobClose
CALL Check(RobRead% = ROBNOTOPEN, "@READ on a closed port says so")
TestSummary

' A syntax error is answered 0 and reported with the command; nothing moves.
SUB TestAcknowledgments
    DIM before AS StepRecord
    before = RobotAt
    CALL Check(RobCommand%("XYZZY", ROBREPLYSECONDS) = ROBREFUSED, "unknown command refused")
    CALL Check(INSTR(RobMessage$, "@XYZZY") > 0, "refusal names the command: " + RobMessage$)
    CALL Check(RobCommand%("STEP 300,10", ROBREPLYSECONDS) = ROBREFUSED, "speed 300 refused by the robot")
    CALL Check(RobRead% = ROBOK, "@READ after refusals: " + RobMessage$)
    CALL Check(RobotRegs.J1 = before.J1, "a refused @STEP moved nothing")
    CALL Check(RobStepJoints%(ROBMAXSPEED + 1, 10, 0, 0, 0, 0, 0) = ROBBADARGUMENT, "speed 246 is not sent")
    CALL Check(RobResume%(ROBAUTOSPEED) = ROBNOTHINGTORESUME, "no STOP, so nothing to make up: " + RobMessage$)
END SUB

' Moves through KINEMAT arrive where asked, by the registers.
SUB TestCartesian
    DIM pose AS PoseRecord, where AS PoseRecord, expected AS StepRecord, code%
    KinSetPose pose, 10, 3, 6, -60, 20, 1
    code% = KinBackward%(pose, KINROLLARM, expected)
    CALL Check(RobCartesian%(ROBAUTOSPEED, pose, KINROLLARM) = ROBOK, "Cartesian move: " + RobMessage$)
    CALL Check(RobRead% = ROBOK, "@READ after the Cartesian move: " + RobMessage$)
    CALL Check(RobotRegs.J1 = expected.J1 AND RobotRegs.J2 = expected.J2 AND RobotRegs.J3 = expected.J3, "base, shoulder, elbow registers as solved")
    CALL Check(RobotRegs.J4 = expected.J4 AND RobotRegs.J5 = expected.J5 AND RobotRegs.J6 = expected.J6, "wrist and hand registers as solved")
    CALL Check(RobWhere%(KINROLLARM, where) = ROBOK, "where the hand is: " + RobMessage$)
    CALL CheckNear(CDBL(where.X), 10#, .03#, "forward solution of the registers: X")
    CALL CheckNear(CDBL(where.Y), 3#, .03#, "Y")
    CALL CheckNear(CDBL(where.Z), 6#, .03#, "Z")
    CALL CheckNear(CDBL(where.Grip), 1#, .005#, "hand opening")

    KinSetPose pose, 30, 0, 6, -90, 0, 0
    CALL Check(RobCartesian%(ROBAUTOSPEED, pose, KINROLLARM) = ROBUNREACHABLE, "30 in away is refused before sending")
    CALL Check(INSTR(RobMessage$, "Reach out of range") = 1, "and says why: " + RobMessage$)
END SUB

' The other commands' wrappers.
SUB TestCommands
    DIM home AS StepRecord
    CALL Check(RobMoveTo%(ROBAUTOSPEED, home) = ROBOK, "back home: " + RobMessage$)
    CALL Check(RobStepJoints%(ROBAUTOSPEED, 0, 0, 0, 0, 0, 371) = ROBOK, "open the hand 1 in: " + RobMessage$)
    CALL Check(RobCloseHand%(235) = ROBOK, "@CLOSE: " + RobMessage$)
    CALL Check(Robot.PosKnown, "registers known after @CLOSE")
    CALL Check(RobotAt.J6 - RobotAt.J3 < 371, "@CLOSE closed the hand some way")
    CALL Check((Robot.InputByte AND 1) = 1, "grip switch bit set after @CLOSE")
    CALL Check(RobSetOutputs%(129) = ROBOK, "outputs 0 and 7 (MODE and RUN lights): " + RobMessage$)
    CALL Check(RobSetOutputs%(512) = ROBBADARGUMENT, "outputs above 511 are not sent")
    CALL Check(RobDelay%(0) = ROBOK, "@DELAY 0: " + RobMessage$)
    CALL Check(RobDelay%(256) = ROBBADARGUMENT, "@DELAY 256 is not sent")
    CALL Check(RobArm%("!") = ROBOK, "@ARM!: " + RobMessage$)
    CALL Check(RobRead% = ROBOK, "@READ armed by !: " + RobMessage$)
    CALL Check(RobArm%("@") = ROBOK, "back to @: " + RobMessage$)
    CALL Check(RobArm%("") = ROBBADARGUMENT, "@ARM needs a character")
    CALL Check(RobQDump%("TQDUMP.TXT") = ROBOK, "@QDUMP: " + RobMessage$)
    PRINT "@QDUMP: "; RobMessage$
    CALL Check(RobQWrite%("0,0,0,0,0,0,0,0") = ROBOK, "@QWRITE: " + RobMessage$)
    CALL Check(RobRun%(-1) = ROBBADARGUMENT, "@RUN -1 is not sent")
END SUB

' Moves by joint steps; the tracked position agrees with @READ.
SUB TestMoves
    DIM moveSteps AS StepRecord
    moveSteps.J1 = 150
    moveSteps.J2 = -100
    moveSteps.J4 = 40
    CALL Check(RobStep%(ROBAUTOSPEED, moveSteps) = ROBOK, "@STEP: " + RobMessage$)
    CALL Check(RobotAt.J1 = 150 AND RobotAt.J2 = -100 AND RobotAt.J4 = 40, "commanded position tracked")
    CALL Check(RobRead% = ROBOK, "@READ after @STEP: " + RobMessage$)
    CALL Check(RobotRegs.J1 = 150 AND RobotRegs.J2 = -100 AND RobotRegs.J4 = 40 AND RobotRegs.J3 = 0, "registers as commanded")
    ' The handout's formula: elbow 100 moves motor 6 by 100 too (J6 = E + G).
    CALL Check(RobStepJoints%(ROBAUTOSPEED, 0, 0, 100, 0, 0, 0) = ROBOK, "elbow move: " + RobMessage$)
    CALL Check(RobotAt.J3 = 100 AND RobotAt.J6 = 100, "hand motor follows the elbow")
    CALL Check(RobStepJoints%(ROBAUTOSPEED, 0, 0, 0, 30, 10, 0) = ROBOK, "pitch 30 roll 10: " + RobMessage$)
    CALL Check(RobotAt.J4 = 40 + 20 AND RobotAt.J5 = 40, "wrists move P-R and P+R")
    CALL Check(Robot.LastSpeed = 237, "automatic speed with no load is 237, got" + STR$(Robot.LastSpeed))
END SUB

' Start a move, poll while it runs, and be refused another command meanwhile.
SUB TestPolling
    DIM moveSteps AS StepRecord, other AS StepRecord, polls&, status%, started!, took!
    moveSteps.J1 = 300
    started! = TIMER
    CALL Check(RobStartStep%(200, moveSteps) = ROBOK, "start a move: " + RobMessage$)
    CALL Check(RobPollAck% = ROBMOVING, "first poll: still moving")
    CALL Check(RobRead% = ROBBUSY, "no command while a move is in flight")
    ' A refused start must leave the move in flight and its target alone.
    other.J1 = -200
    CALL Check(RobStartStep%(200, other) = ROBBUSY, "no second move while one is in flight")
    CALL Check(RobSetOutputs%(0) = ROBBUSY, "no outputs while a move is in flight")
    DO
        polls& = polls& + 1
        status% = RobPollAck%
    LOOP WHILE status% = ROBMOVING
    took! = ElapsedSince!(started!)
    CALL Check(status% = ROBOK, "move finished: " + RobMessage$)
    PRINT "300 half-steps at sp 200 took"; took!; "s,"; polls&; "polls"
    ' 300 half-steps at 130.9 per second: 2.3 s, more with the ramps.
    CALL Check(took! >= 2 AND took! < RobMoveSeconds!(200, moveSteps) * ROBMOVESLACK + ROBREPLYSECONDS, "move time plausible")
    CALL Check(polls& > 10, "the caller got control while the arm moved")
    CALL Check(RobotAt.J1 = 450, "position after the polled move, believed J1 =" + STR$(RobotAt.J1))
    CALL Check(RobRead% = ROBOK AND RobotRegs.J1 = 450, "and by @READ, J1 =" + STR$(RobotRegs.J1))
END SUB

' @READ's report, including the handout's I = 1800 example.
SUB TestReadParsing
    CALL Check(RobParseRead%("1,-2,3,-4,5,-6,1800") = ROBOK, "parse a report")
    CALL Check(RobotRegs.J1 = 1 AND RobotRegs.J2 = -2 AND RobotRegs.J6 = -6, "registers parsed")
    CALL Check(Robot.LastKey = 7, "I = 1800: last key 7 (STOP)")
    CALL Check(Robot.InputByte = 8, "I = 1800: input byte 8")
    CALL Check(RobParseRead%("1,2,3") = ROBBADREPLY, "too few fields")
    CALL Check(RobParseRead%("1,2,3,4,5,6,7,8") = ROBBADREPLY, "too many fields")
    CALL Check(RobParseRead%("1,2,x,4,5,6,7") = ROBBADREPLY, "a field that is no number")
    CALL Check(RobParseRead%("1,2,,4,5,6,7") = ROBBADREPLY, "an empty field")
END SUB

' Appendix A's speed formula and the no-slip choice for each load.
SUB TestSpeeds
    DIM moveSteps AS StepRecord
    CALL CheckNear(CDBL(RobStepRate!(238)), 423.5#, .1#, "rate at sp 238")
    CALL CheckNear(CDBL(RobStepRate!(221)), 211.8#, .1#, "rate at sp 221")
    CALL CheckNear(CDBL(RobStepRate!(183)), 100#, .01#, "rate at sp 183")
    moveSteps.J2 = 100
    CALL Check(RobSafeSpeed%(moveSteps) = 237, "no load: sp 237 (400 half-steps/s)")
    CALL Check(RobSetLoad%(8) = ROBOK, "8 oz load")
    CALL Check(RobSafeSpeed%(moveSteps) = 220, "8 oz: sp 220, got" + STR$(RobSafeSpeed%(moveSteps)))
    CALL Check(RobStepRate!(RobSafeSpeed%(moveSteps)) <= 206, "8 oz: under 206 half-steps/s")
    CALL Check(RobSetLoad%(16) = ROBOK, "16 oz load")
    CALL Check(RobSafeSpeed%(moveSteps) = 182, "16 oz: sp 182, got" + STR$(RobSafeSpeed%(moveSteps)))
    ' The load binds the lifting shoulder; the base and the wrist keep
    ' their own, faster table speeds.
    moveSteps.J2 = 0
    moveSteps.J4 = 50
    CALL Check(RobSafeSpeed%(moveSteps) = 232, "16 oz, wrist only: sp 232 (1.31 rad/s), got" + STR$(RobSafeSpeed%(moveSteps)))
    CALL Check(RobStepRate!(RobSafeSpeed%(moveSteps)) <= 1.31 * 244.4, "16 oz, wrist only: under the table's 1.31 rad/s")
    CALL Check(RobSetLoad%(8) = ROBOK, "8 oz load again")
    moveSteps.J4 = 0
    moveSteps.J1 = 500
    CALL Check(RobSafeSpeed%(moveSteps) = 237, "8 oz, base only: sp 237, got" + STR$(RobSafeSpeed%(moveSteps)))
    moveSteps.J2 = 1
    CALL Check(RobSafeSpeed%(moveSteps) = 220, "8 oz, base and a little shoulder: sp 220, got" + STR$(RobSafeSpeed%(moveSteps)))
    moveSteps.J1 = 0
    moveSteps.J2 = 100
    CALL Check(RobSetLoad%(17) = ROBBADARGUMENT, "17 oz is over the rating")
    CALL Check(RobSetLoad%(0) = ROBOK, "back to no load")
    CALL CheckNear(CDBL(RobMoveSeconds!(200, moveSteps)), 100 / RobStepRate!(200), .001#, "move time of the longest motor")
END SUB
