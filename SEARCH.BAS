' SEARCH.BAS - built by "python -m labrun.flatten build"
' from LIB/MAIN.BAS with LIB/KINEMAT.BAS, LIB/SCANMAP.BAS, LIB/SEEKER.BAS,
' LIB/SERLINE.BAS, LIB/ADC.BAS, LIB/ROBOTIO.BAS, LIB/SETTINGS.BAS,
' LIB/SWEEP.BAS.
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
'==== LIB/SCANMAP.BAS: heading and DECLAREs ====
' SCANMAP.BAS - the live search screen: a status block (phase, elapsed
' time, best reading, where the hand is) and a small map of the readings
' over azimuth and elevation, brighter characters for more light.
'
' Uses: none
'
' Screen rows (80 x 25 text): 1 title, 3-5 status, 7-19 the map, 21-23
' messages.  Each map cell covers MAPAZSTEP degrees of azimuth and
' MAPELSTEP of elevation and shows the brightest reading taken in it.

DECLARE FUNCTION MapShade$ (level!)
DECLARE SUB MapDraw (azMin!, azMax!, elMin!, elMax!)
DECLARE SUB MapMark (az!, el!, level!)
DECLARE SUB MapNote (text$)
DECLARE SUB MapStatus (phase$, elapsed!, best!, az!, el!, radius!)
'==== LIB/SEEKER.BAS: heading and DECLAREs ====
' SEEKER.BAS - the arithmetic of the search: where along a sweep each
' reading was taken, where a sweep's peak lies, whether a sweep has gone
' past its peak, which steps in its readings are room light, and the part
' of the reach shell the point can be on.
'
' Uses: none
'
' No robot, no card and no screen here: everything is a pure function of
' its arguments, written in the dialect QBasic 1.1 and QB64 share, so that
' TESTS/TSEEKER.BAS runs under both.  SWEEP.BAS does the moving and
' sensing and calls these.
'
' A sweep is one straight move in joint space from a start pose to an end
' pose, with the photoresistor read continuously while the arm moves.  Its
' readings are kept in a SINGLE array, index 1 to n, in the order taken.
' Each reading is the mean of a block of conversions lasting one period of
' the room lights' flicker, so flicker averages out of every reading.

DECLARE FUNCTION SkArcSin! (s!)
DECLARE FUNCTION SkCellSlope! (share!)
DECLARE FUNCTION SkClamp! (x!, lo!, hi!)
DECLARE FUNCTION SkDetrendedPeak% (values!(), first%, last%, halfWidth%, smooth%, maxStep!, height!)
DECLARE FUNCTION SkEndPeak% (values!(), first%, last%, edge%, span%, least!, fromStart%, rise!)
DECLARE FUNCTION SkIsStep% (values!(), k%, jump!, minJump!)
DECLARE SUB SkLargestRise (values!(), first%, last%, top!, floorBefore!)
DECLARE FUNCTION SkLowestElevation! (reach!, minHeight!, shoulderHeight!)
DECLARE FUNCTION SkPeakIndex! (values!(), first%, last%, halfWidth%)
DECLARE FUNCTION SkPeakPassed% (top!, floorBefore!, latest!, minRise!, dropShare!)
DECLARE FUNCTION SkProminentPeak% (values!(), first%, last%, prominence!)
DECLARE FUNCTION SkReadingFraction! (k%, n%, blockSec!, leadSec!, tailSec!)
DECLARE SUB SkRemoveSteps (values!(), first%, last%, minJump!, steps%)
DECLARE FUNCTION SkSightElevation! (across!, up!, pitch!, reach!)
DECLARE FUNCTION SkSmoothed! (values!(), first%, last%, k%, halfWidth%)
DECLARE FUNCTION SkSplitShare! (baseSteps&, otherSteps&, slowRate!, fastRate!, extraSec!)
DECLARE FUNCTION SkTrendHeight! (values!(), k%, halfWidth%, smooth%)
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
'==== LIB/ADC.BAS: heading and DECLAREs ====
' ADC.BAS - the photoresistor and the LEDs: the A/D card and 8255 of
' Appendix C of the Lab 1 handout, or the bench's sensor bridge.
'
' Uses: SERLINE
'
' Two back ends, one set of calls:
'  * the card itself at I/O ports 768-783 (the lab PC);
'  * the sensor bridge, for DOS emulators that cannot reach those ports
'    (they read 255 there): set LABSENSOR=COM1 (or COM2) in DOS before
'    starting QBasic, and every port access goes over that COM port as one
'    request line and one reply line, each ending in CR, at 9600,N,8,1:
'        O <port>,<value>   writes a byte            reply 1
'        I <port>           reads a byte             reply 0-255
'        A                  one complete conversion  reply 0-4095
'    (a malformed request is answered ?).
'
' Codes are offset binary: 2048 is 0 V, 4095 the top of the range.  The
' photoresistor on channel 0 gives 0 V in the dark and more with more
' light, so its readings run from 2048 up.  Gain codes 0-3 mean gains
' 1, 2, 4, 8.
'
' Every function returns a status (ADCxxx); AdcMessage$ says what went
' wrong.  Nothing here prints.

DECLARE FUNCTION AdcAutoGain% (samples%, average!)
DECLARE FUNCTION AdcBridgeAsk% (request$, reply%)
DECLARE FUNCTION AdcConvert% (value%)
DECLARE FUNCTION AdcFail% (code%, text$)
DECLARE FUNCTION AdcGainFactor% (gainCode%)
DECLARE FUNCTION AdcLedBit% (led%)
DECLARE FUNCTION AdcLedOff% (led%)
DECLARE FUNCTION AdcLedOn% (led%)
DECLARE FUNCTION AdcMessage$ ()
DECLARE FUNCTION AdcOpen% ()
DECLARE FUNCTION AdcPortIn% (port%, value%)
DECLARE FUNCTION AdcPortOut% (port%, value%)
DECLARE FUNCTION AdcProbe% ()
DECLARE FUNCTION AdcReadAverage% (samples%, average!)
DECLARE FUNCTION AdcReadSync% (pattern%, samples%, sensed!)
DECLARE FUNCTION AdcSetInput% (channel%, gainCode%)
DECLARE FUNCTION AdcSetLeds% (pattern%)
DECLARE FUNCTION AdcVolts! (average!, gainCode%)
DECLARE SUB AdcClose ()
DECLARE SUB AdcWait (seconds!)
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
'==== LIB/SETTINGS.BAS: heading and DECLAREs ====
' SETTINGS.BAS - the settings a lab changes without editing the program,
' read from SEARCH.CFG beside SEARCH.BAS.
'
' Uses: none
'
' SEARCH.CFG holds lines "NAME = value"; a line starting with ' or # and
' blank lines are comments.  Every setting has a built-in default (the
' SETDEF... constants), so a missing file or a missing line is fine; an
' unknown name or a value out of range is reported with its line number,
' and the program stops before it touches the robot.
'
'   COMPORT     robot's serial port, COM1 or COM2           (COM2)
'   LOADOZ      ounces carried in the hand (slows the motors) (0)
'   GAIN        converter gain 1, 2, 4 or 8                  (1)
'   LEDS        port C pattern lit while searching, 16-240   (240: all four)
'   AZLEDS      pattern of the last azimuth sweep            (160: LEDs 1, 3)
'   ELLEDS      pattern of the last elevation sweep          (80: LEDs 2, 4)
'   REACH       radius of the shell the point is on, in      (17.5)
'   MINHEIGHT   the point is at least this high, in          (1)
'   AZLIMIT     the point's azimuth is within +-, degrees    (80)
'   ELMAX       the point's elevation is at most, degrees    (60)
'   SCANRADIUS  radius of the first-light sweeps, in         (9.5)
'   SCANELEV    elevation of the first azimuth sweep, deg    (20)
'   MINSIGNAL   rise in counts that counts as light          (40)
'   CELLLAG     the photoresistor's lag behind the light, s  (.02)
'   FLICKERHZ   room-light flicker: 2 x mains frequency, Hz  (120)
'   FINESPEED   @STEP speed code of the final sweeps         (220)
'   TRAINSPEED  @STEP speed code for the pendant (@SET)      (200)

DECLARE FUNCTION CfgApply% (nameText$, value!, lineNo%)
DECLARE FUNCTION CfgMessage$ ()
DECLARE FUNCTION CfgRangeError% (nameText$, lo!, hi!, lineNo%)
DECLARE FUNCTION CfgRead% (fileNum%)
DECLARE SUB CfgDefaults ()
'==== LIB/SWEEP.BAS: heading and DECLAREs ====
' SWEEP.BAS - the search itself: moving the hand over shells about the
' shoulder while the photoresistor is read, and the three phases that use
' those sweeps to find the point (README.TXT section 3 explains them;
' TOOLS/research/SEARCH-DESIGN.txt logs the measurements behind them).
'
' Uses: KINEMAT, ROBOTIO, ADC, SEEKER, SCANMAP, SETTINGS, SERLINE
'
' Poses.  The hand always points straight out along the radius from the
' shoulder (pitch = elevation, roll 0, hand closed), so a pose is three
' numbers: azimuth and elevation in degrees and radius in inches, the
' shell coordinates of KINEMAT.  The transducer at the point looks back at
' the shoulder, so a hand on the line from the shoulder to the point both
' sits in the LEDs' beam and looks straight at them.
'
' Sweeps.  A sweep is one or more @STEP moves (segments) started without
' waiting; while each runs, the converter is read in blocks, each block
' the mean of enough conversions to last one flicker period of the room
' lights, and the acknowledgment is polled after every block.  Where the
' arm was at each block is worked out afterwards from the block's place
' in its segment (SkReadingFraction!).  Sweeps that locate the point run
' towards larger azimuth or smaller elevation (first light's sweep up from
' the row only brings the climb near it), and so does the final
' approach: every joint then moves in its positive direction (Table A-1:
' counterclockwise, bending downward), the way the calibration left its
' gear slack taken up (MAIN.BAS).  The hand arrives where the sweeps saw
' the peak, and the registers agree with the arm about where that is.
'
' Phases.  1, first light: an azimuth sweep across the whole range at the
' small radius SCANRADIUS, where the LEDs are seen from up to about 35
' degrees away; then, when that row saw the light clearly, a look up and
' down with the wrist alone (SwLook%), which tells roughly how far up or
' down the light is; then an elevation sweep through the brightest azimuth
' on the first climb shell, where the peak is sharper (it stands out of
' drifting room light sooner, and serves the climb as its elevation
' sweep), over the look's range, up from the row when the look was
' brightest at its top, or else over all elevations; each sweep ends early
' once the light has peaked and fallen.  2, climb: on the first climb shell
' an azimuth sweep, on the second one an azimuth and an elevation sweep,
' each lit by a pair of LEDs that uneven LEDs cannot pull off the point
' (SwFineSweep%); each sweep is centred on the last estimate, and its peak
' must lie inside it (otherwise the sweep is moved and repeated), and the
' first shell must see light at all, or first light was fooled and goes on
' with its next row (lower, then higher).  3, the approach to the point on
' the reach shell.

DECLARE FUNCTION SwApproach% (az!, el!)
DECLARE FUNCTION SwBlock% (value!)
DECLARE FUNCTION SwCentred% (alongAzimuth%, az!, el!, radius!, halfWidth!, sp%)
DECLARE FUNCTION SwClimb% (az!, el!, counts!, confirmed%)
DECLARE FUNCTION SwEndPeak% (az!, el!, least!, fromStart%)
DECLARE FUNCTION SwFallShare! (rise!)
DECLARE FUNCTION SwFellFromStart% ()
DECLARE FUNCTION SwFirstFall! ()
DECLARE FUNCTION SwFineSweep% (alongAzimuth%, pattern%, az!, el!, sawLight%)
DECLARE FUNCTION SwFirstLight% (row%, found%, az!, el!)
DECLARE FUNCTION SwGoTo% (az!, el!, radius!)
DECLARE FUNCTION SwLedCount% (pattern%)
DECLARE FUNCTION SwLedLook% (found%, az!, el!)
DECLARE FUNCTION SwLedRow% (sensed!)
DECLARE FUNCTION SwLight% (pattern%)
DECLARE FUNCTION SwLine% (fromAz!, fromEl!, toAz!, toEl!, radius!, sp%, az!, el!)
DECLARE FUNCTION SwLook% (peakAz!, el!, highEl!, lowEl!, looked%, above%)
DECLARE FUNCTION SwLowest! (first%, last%)
DECLARE FUNCTION SwMessage$ ()
DECLARE FUNCTION SwPassedClean% ()
DECLARE FUNCTION SwPassedUnder% ()
DECLARE FUNCTION SwRiseNear! (reading!, counts!)
DECLARE FUNCTION SwSawLight% ()
DECLARE FUNCTION SwRowAgain% ()
DECLARE FUNCTION SwRowPeak% (fromStart%, az!, el!, margin!)
DECLARE FUNCTION SwRowSweep% (toAz!, rowEl!, fell%)
DECLARE FUNCTION SwSegmentOf% (k%)
DECLARE FUNCTION SwMove% (az!, el!, radius!, tilt!, sp%, sampling%)
DECLARE FUNCTION SwStandsOut% (counts!)
DECLARE FUNCTION SwStartedOnBump% ()
DECLARE FUNCTION SwStepNear% (k%)
DECLARE FUNCTION SwSyncRead% (sensed!)
DECLARE FUNCTION SwElevationSweep% (az!, fromEl!, toEl!, radius!)
DECLARE FUNCTION SwSweepUp% (az!, el!, fromEl!, radius!, found%)
DECLARE FUNCTION SwSweepTo% (az!, el!, radius!, tilt!, sp%, segmentDeg!, stopEarly%)
DECLARE FUNCTION SwTopAtStart% ()
DECLARE FUNCTION SwTopInside% ()
DECLARE FUNCTION SwTopOnEarlyJump% ()
DECLARE FUNCTION SwTrendHalfWidth% ()
DECLARE FUNCTION SwTrendPeak% (az!, el!, least!)
DECLARE FUNCTION SwTrendPassed% ()
DECLARE FUNCTION SwTargetFor% (az!, el!, radius!, target AS ANY)
DECLARE FUNCTION SwTilted% (tilt!, target AS ANY)
DECLARE FUNCTION SwTiltLimit! (az!, el!, tilt!)
DECLARE SUB SwBegin ()
DECLARE SUB SwCleanPeak (az!, el!)
DECLARE SUB SwDoubt (rise!, az!, el!)
DECLARE SUB SwElevationPeak (az!, el!)
DECLARE SUB SwInit (searchStart!, blockReads%, blockSec!, dark!)
DECLARE SUB SwLocate (az!, el!)
DECLARE SUB SwPeak (az!, el!, strict%)
DECLARE SUB SwShow (phase$)
DECLARE SUB SwTakePeak (k%, rise!, az!, el!)
'==== LIB/MAIN.BAS: heading and DECLAREs ====
' MAIN.BAS - SEARCH.BAS's main program: Lab 1's search for the unknown
' point at the end of the TeachMover's reach.
'
' Uses: KINEMAT, SERLINE, ROBOTIO, ADC, SEEKER, SCANMAP, SETTINGS, SWEEP
'
' What it does, in order: reads SEARCH.CFG; checks that the robot answers
' and that the A/D card answers, and stops with a plain message if not;
' calibrates (the operator brings the arm to the home pose with the teach
' pendant) or trusts the registers when told the arm is calibrated; tests
' the sensor (dark and lit readings, converter speed); then, for each
' search, waits for a key, searches with a live screen, announces TARGET
' FOUND with X, Y, Z in inches, moves the hand there and shows the time
' from the key press to the hand's arrival.  Afterwards: search again,
' return home, or quit.  With no light anywhere it says so and parks the
' arm in front of the robot, clear of the table.  Every robot or sensor
' failure is shown in words.
'
' The search is SWEEP.BAS (README.TXT section 3 explains it); this file is
' the conversation with the operator.

DECLARE FUNCTION AskKey$ (prompt$, allowed$)
DECLARE FUNCTION Calibrate% ()
DECLARE FUNCTION GainCodeFor% (gain%)
DECLARE FUNCTION GoHome% ()
DECLARE FUNCTION RunSearch% (started!)
DECLARE FUNCTION SelfTest% ()
DECLARE SUB Finish (text$)
DECLARE SUB ShowTitle ()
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
'==== LIB/SCANMAP.BAS: module-level code ====

CONST MAPAZSTEP = 5
CONST MAPELSTEP = 10
CONST MAPMAXCOLS = 40
CONST MAPMAXROWS = 12
CONST MAPTOPROW = 7
CONST MAPLEFTCOL = 8
CONST MAPSTATUSROW = 3
CONST MAPNOTEROW = 21
CONST MAPWIDTH = 79
' From no light to full scale: blank, then ever denser characters.
CONST MAPSHADES = " .:-=+*#%@"

TYPE MapRecord
    AzMin AS SINGLE
    ElMax AS SINGLE
    Cols AS INTEGER
    Rows AS INTEGER
END TYPE

DIM SHARED ScanMap AS MapRecord
DIM SHARED MapLevel(1 TO MAPMAXCOLS, 1 TO MAPMAXROWS) AS SINGLE
'==== LIB/SEEKER.BAS: module-level code ====

CONST SKPI = 3.141592653589793#
' Readings apart that SkDetrendedPeak% and SkRemoveSteps compare when
' looking for a step: a lamp switched on lifts the cell within about this
' many (its rise time, 15-40 ms, is a few readings); drift and the LEDs'
' broad bump do not.  A reading lasts one flicker period, and the sweep's
' loop about 1 ms more on the bench's PC (a little more or less on a slower
' or faster one), so 10 readings are about 0.09 s.  (It was 12 while a
' reading lasted only four fifths of a period; 12 whole ones took steep
' stretches of the LEDs' bump on the 13 in shell for lamps.)
CONST SKSTEPSPAN = 10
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
'==== LIB/ADC.BAS: module-level code ====

' Ports (Appendix C).
CONST ADCCONTROLPORT = 768
CONST ADCLOWPORT = 770
CONST ADCHIGHPORT = 771
CONST PPIPORTC = 774
CONST PPICONTROLPORT = 775
' 8255 mode 147: port C's high nibble (the LEDs) out, everything else in.
CONST PPIMODELEDS = 147

' Port 768: bit 7 set when the converter is not busy; bits 3-4 gain and
' bits 0-2 channel, written as channel + 8 * gain and read back.
CONST ADCNOTBUSY = 128
CONST ADCGAINWEIGHT = 8
CONST ADCSETTINGSMASK = 31
CONST ADCHIGHMASK = 15
CONST ADCBYTE = 256
CONST ADCMAXCHANNEL = 7
CONST ADCMAXGAINCODE = 3
' Two settings for the probe: channel 0 gain 1, and channel 5 gain 4.
CONST ADCPROBEA = 0
CONST ADCPROBEB = 21
' A conversion takes microseconds; this many status polls without the
' not-busy bit means the converter is not working.
CONST ADCBUSYPOLLS = 1000

CONST ADCFULLSCALE = 4095
CONST ADCZEROVOLTS = 2048
CONST ADCCOUNTSPERVOLT = 409.6
' A reading this close to either end of the range may be clipped.
CONST ADCCLIPMARGIN = 2

' LEDs on port C's high nibble: LED 1 is bit 7 ... LED 4 is bit 4.
CONST LED1 = 128
CONST LED2 = 64
CONST LED3 = 32
CONST LED4 = 16
CONST LEDALL = 240
CONST LEDNONE = 0

' The CdS cell answers light in tens of milliseconds and darkness in
' hundreds; synchronous reads wait this long (seconds) after switching.
CONST ADCRISESECONDS = .1
CONST ADCFALLSECONDS = .4

' Sensor bridge.
CONST ADCBRIDGESETTINGS = ":9600,N,8,1,CS0,DS0,CD0"
CONST ADCBRIDGESECONDS = 1
' The longest answer the bridge gives, 4095.
CONST ADCMAXREPLYLENGTH = 4

' Status codes.
CONST ADCOK = 0
CONST ADCNOCARD = 1
CONST ADCTIMEOUT = 2
CONST ADCOVERLOAD = 3
CONST ADCBRIDGEFAIL = 4
CONST ADCBADARGUMENT = 5
CONST ADCNOTOPEN = 6

TYPE AdcRecord
    Ready AS INTEGER
    Bridge AS INTEGER
    BridgeName AS STRING * 4
    Channel AS INTEGER
    GainCode AS INTEGER
    Leds AS INTEGER
    RiseSeconds AS SINGLE
    FallSeconds AS SINGLE
END TYPE

DIM SHARED Adc AS AdcRecord
DIM SHARED AdcPending AS STRING
DIM SHARED AdcMessageText AS STRING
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
'==== LIB/SETTINGS.BAS: module-level code ====

CONST SETDEFLOADOZ = 0
CONST SETDEFGAIN = 1
CONST SETDEFLEDS = 240
' The last sweeps near the point light a pair of LEDs on a line through
' the point across the sweep (SwFineSweep% in SWEEP.BAS): for a diamond
' with LED 1 on top, LEDs 1 and 3 for azimuth, LEDs 2 and 4 for elevation.
CONST SETDEFAZLEDS = 160
CONST SETDEFELLEDS = 80
CONST SETDEFREACH = 17.5
CONST SETDEFMINHEIGHT = 1
CONST SETDEFAZLIMIT = 80
CONST SETDEFELMAX = 60
CONST SETDEFSCANRADIUS = 9.5
CONST SETDEFSCANELEV = 20
CONST SETDEFMINSIGNAL = 40
CONST SETDEFCELLLAG = .02
CONST SETDEFFLICKERHZ = 120
CONST SETDEFFINESPEED = 220
CONST SETDEFTRAINSPEED = 200

CONST CFGOK = 0
CONST CFGBAD = 2

TYPE SettingsRecord
    ComPort AS STRING * 4
    LoadOz AS SINGLE
    Gain AS INTEGER
    Leds AS INTEGER
    AzLeds AS INTEGER
    ElLeds AS INTEGER
    Reach AS SINGLE
    MinHeight AS SINGLE
    AzLimit AS SINGLE
    ElMax AS SINGLE
    ScanRadius AS SINGLE
    ScanElev AS SINGLE
    MinSignal AS SINGLE
    CellLag AS SINGLE
    FlickerHz AS SINGLE
    FineSpeed AS INTEGER
    TrainSpeed AS INTEGER
END TYPE

DIM SHARED Setting AS SettingsRecord
DIM SHARED CfgMessageText AS STRING
'==== LIB/SWEEP.BAS: module-level code ====

CONST SWMAXREADINGS = 2500
CONST SWMAXSEGMENTS = 40
' Status codes beyond ROBOTIO's: the arm cannot take the pose, or the
' converter failed.
CONST SWUNREACHABLE = 101
CONST SWSENSORFAIL = 102
' First light: segments of this many degrees, so the sweep can stop soon
' after the peak; a peak counts as passed once the light has fallen back
' by this share of its rise.
CONST SWSEGMENTDEG = 12
' A row's segments are longer: every segment's end costs about 0.12 s
' (the arm slows to a stop and starts again, the acknowledgment and the
' next command cross the line), and a row covers up to 176 degrees, while
' a longer segment only makes the stop after the peak come half a segment
' (at 20 degrees a second) later on average.  Over a row of L degrees
' that costs least near SQR(5 * L) degrees: 17 for a row of 60.
CONST SWROWSEGDEG = 18
CONST SWDROPSHARE = .4
' An elevation sweep up from the row starts far below the peak, low on the
' cell's curve, where a count stands for far less light than near the
' top: 40 % of its rise back took the lit lab 13 degrees past a point at
' elevation 46, where the LEDs' light had fallen to a fourteenth, and 25 %
' took 11.  So it stops once the light has fallen back by this share
' (Sweep.Rising).
CONST SWRISEDROP = .25
' A lamp switched on after a sweep's peak is looked for up to this many
' readings (about 0.65 s, at 9.2 ms a reading) before the top that its
' step made.
CONST SWSTEPBACK = 72
' Readings on each side averaged when locating a peak.
CONST SWSMOOTH = 1
' Readings either side of the brightest one searched for the peak.
CONST SWPEAKWINDOW = 12
' A row's second look (SwTrendPeak): the straight line is drawn through
' readings this many degrees either side (the LEDs' bump at SCANRADIUS is
' about this wide for a point 25-30 degrees off the row), each averaged
' over this many neighbours either side.
CONST SWTRENDDEG = 25
CONST SWTRENDSMOOTH = 3
' During a row in a bright room the second look is worked out as the row
' goes, at every SWTRENDSTRIDE-th reading, and the row stops once a bump
' of MINSIGNAL / SWTRENDSTOP lies SWTRENDDEG and half as much again
' behind the hand (SwTrendPassed%).
CONST SWTRENDSTRIDE = 6
CONST SWTRENDSTOP = 4
' In a bright room (SWLOOKDARK) the room light drifts (on the bright
' benches by 15 % over 20 s), and over a row of 10 s that makes a hump of
' up to 44 counts of prominence, more than a faint LED bump.  There a
' row's peak is taken on prominence only if it rises SWDRIFTRISE times
' MINSIGNAL; below that the second look, which a hump 10 s wide hardly
' moves, comes first, and takes a bump of MINSIGNAL / SWDRIFTFAINT.
CONST SWDRIFTRISE = 1.25
CONST SWDRIFTFAINT = 8
' First light's look up and down (SwLook%): the wrist tilts the hand from
' at most SWLOOKUP degrees above the radius down to at most SWLOOKDOWN
' below it (less where it cannot bend so far; tried SWLOOKSTEP apart), in
' segments of SWLOOKSEGDEG.  The point lies between SWLOOKSHARE of the way
' from the row to where the brightest look's line of sight meets the
' reach shell and that place itself, give or take SWLOOKMARGIN degrees.
CONST SWLOOKUP = 60
CONST SWLOOKDOWN = -75
CONST SWLOOKSTEP = 5
CONST SWLOOKSEGDEG = 33
' The look is taken where the row ended, if that is within SWLOOKAWAY
' degrees of the row's peak (the light is broad there), else that far.
CONST SWLOOKAWAY = 15
' Room light grows as the cell tilts up towards the ceiling lamps and
' falls as it tilts down.  In a bright room that change outweighs the
' LEDs' (and a look then costs time or misleads), so there is no look
' when the self-test's LEDs-off reading is above SWLOOKDARK counts (at
' gain 1 about 20 lux on the bench's cell; the lit lab reads about 2500,
' a room with 40 lux of daylight about 3100).
CONST SWLOOKDARK = 2900
' In a bright room a row's rise of MINSIGNAL / SWCLEARSHARE comes from a
' point at most about 22 degrees above or below the row (the bench's
' LEDs: 38-72 counts 10-16 degrees off, 9-31 counts 20-22 degrees off, 6-14
' counts 28 degrees off), so the elevation sweep that replaces the look
' starts SWCLEARSPAN + SWELEVMARGIN above the row, not above ELMAX; a
' top at its start sends it to ELMAX.
CONST SWCLEARSHARE = 2
CONST SWCLEARSPAN = 25
CONST SWLOOKSHARE = .75
CONST SWLOOKMARGIN = 4
' A peak this many readings from either end of a sweep may lie beyond it.
CONST SWEDGE = 3
' ... and a climb sweep's peak located this near an end (degrees).
CONST SWEDGEDEG = .5
' The climb's tests of a rise (SwRiseNear!): the supply the cell runs from
' (assumption: the card's +5 V, Appendix C's full scale at gain 1), and
' the least rise in counts they ever ask for, a couple of the converter's
' steps.
CONST SWCELLVOLTS = 5
CONST SWLEASTRISE = 2
' The climb: how far inside the reach shell its two shells are (in), the
' half-widths of their sweeps (degrees), and how often a sweep may be
' moved to bring its peak inside.
CONST SWCLIMBDEPTH1 = 4.5
CONST SWCLIMBWIDTH1 = 12
CONST SWCLIMBDEPTH2 = 1
CONST SWCLIMBWIDTH2 = 3
CONST SWRECENTRES = 2
' First light sweeps its azimuth rows at these elevations in turn (the
' first is SCANELEV), until one sees light that the climb confirms.  The
' low row comes before the high one because more of the shell lies low.
CONST SWROWS = 3
' The last look before the search gives up (SwLedLook%): each level of
' its synchronous read is the mean of this many readings' conversions.
CONST SWLEDBLOCKS = 8
' Its last resort: this many synchronous reads spread over the region's
' azimuths along the high row (SwLedRow%).
CONST SWROWLOOKS = 5
' A row's faintest rise worth an elevation sweep: MINSIGNAL over this.
CONST SWFAINTSHARE = 4
' The rise an elevation sweep must see: MINSIGNAL over this.
CONST SWELEVSHARE = 2
CONST SWROWLOW = -12
CONST SWROWHIGH = 50
' Serial characters beyond the command text (the CR) and the
' acknowledgment's two characters, at 10 bits each and 9600 baud, plus
' the controller's own parsing time.
CONST SWBITSPERCHAR = 10
CONST SWBAUD = 9600
CONST SWPARSESEC = .002
CONST SWACKCHARS = 2
' A move split in two (SwMove%, SkSplitShare!) costs this much more: the
' second command, its acknowledgment and the arm's start.
CONST SWSPLITSEC = .2
' The final approach: the last move comes from this much lower azimuth
' and higher elevation (degrees), the way the sweeps moved; enough for
' every joint to take up its gear slack (the wrist: 13 half-steps).
CONST SWAPPROACHDEG = 3
CONST SWFULLSCALE = 4095
' Climb sweeps stay within this azimuth (the base stops at 90), and
' between these elevations (below, the hand would near the table; above,
' past the highest point searched by a few degrees).
CONST SWBASEMAX = 88
CONST SWELEVMIN = -25
CONST SWELEVMARGIN = 5
' The highest row is there for points near ELMAX.  Their bump on the first
' climb shell is about 7 degrees wide at half height, so a sweep starting
' only SWELEVMARGIN above ELMAX would show hardly a rise before its top,
' or start flat (the arm getting going) and then climb so steeply that the
' rise looks like a lamp switched on: after that row, and after a row that
' saw the light only rising to its end (a point far above or below it),
' the elevation sweep starts SWHIGHMARGIN above ELMAX; so does a second
' sweep after one that began on the bump (SwStartedOnBump%).
CONST SWHIGHMARGIN = 10

TYPE SweepRecord
    Az AS SINGLE
    El AS SINGLE
    Radius AS SINGLE
    Tilt AS SINGLE
    PeakTilt AS SINGLE
    Count AS INTEGER
    Segments AS INTEGER
    Top AS SINGLE
    TopAt AS INTEGER
    Lowest AS SINGLE
    FloorBefore AS SINGLE
    Latest AS SINGLE
    BlockReads AS INTEGER
    BlockSec AS SINGLE
    TotalBlocks AS LONG
    TotalSec AS SINGLE
    Started AS SINGLE
    Dark AS SINGLE
    Best AS SINGLE
    FallStop AS INTEGER
    BrightRow AS INTEGER
    FaintRow AS INTEGER
    Rising AS INTEGER
    StepJump AS SINGLE
    CleanTop AS SINGLE
    CleanFloor AS SINGLE
    TrendNext AS INTEGER
    TrendAt AS INTEGER
    TrendBest AS SINGLE
    StepSeen AS INTEGER
    StepScanned AS INTEGER
    Doubted AS INTEGER
    DoubtRise AS SINGLE
    DoubtAz AS SINGLE
    DoubtEl AS SINGLE
    AtHome AS INTEGER
    MoveStood AS INTEGER
END TYPE

DIM SHARED Sweep AS SweepRecord
DIM SHARED SwReading(1 TO SWMAXREADINGS) AS SINGLE
' Per segment: its first reading, its number of readings, its text length
' (for the lead time) and the poses it went from and to, with the hand's
' tilt (SwTilted%).
DIM SHARED SegFirst(1 TO SWMAXSEGMENTS) AS INTEGER
DIM SHARED SegCount(1 TO SWMAXSEGMENTS) AS INTEGER
DIM SHARED SegChars(1 TO SWMAXSEGMENTS) AS INTEGER
DIM SHARED SegFromAz(1 TO SWMAXSEGMENTS) AS SINGLE
DIM SHARED SegFromEl(1 TO SWMAXSEGMENTS) AS SINGLE
DIM SHARED SegToAz(1 TO SWMAXSEGMENTS) AS SINGLE
DIM SHARED SegToEl(1 TO SWMAXSEGMENTS) AS SINGLE
DIM SHARED SegFromTilt(1 TO SWMAXSEGMENTS) AS SINGLE
DIM SHARED SegToTilt(1 TO SWMAXSEGMENTS) AS SINGLE
DIM SHARED SwMessageText AS STRING
'==== LIB/MAIN.BAS: module-level code ====

CONST CONFIGFILE = "SEARCH.CFG"
CONST TITLE = "LAB 1 - TeachMover search for the unknown point"
' Seconds the operator has to bring the arm home with the pendant.
CONST TRAINSECONDS = 900
' The self-test: readings averaged, seconds the cell is given to settle
' after the LEDs switch (it answers light in tens of ms, darkness in
' hundreds), and seconds spent timing the converter.
CONST TESTREADS = 64
CONST DARKSETTLESEC = 1.5
CONST LITSETTLESEC = .2
CONST RATESECONDS = .5
CONST PROMPTROW = 23

' What the self-test measured, for the sweeps.
TYPE SensorRecord
    PerBlock AS INTEGER
    BlockSec AS SINGLE
    Dark AS SINGLE
END TYPE

DIM SHARED Sensor AS SensorRecord

DIM status%, choice$, started!, settingsFile%

CLS
ShowTitle
CfgDefaults
settingsFile% = FREEFILE
ON ERROR GOTO NoSettingsFile
OPEN CONFIGFILE FOR INPUT AS #settingsFile%
ON ERROR GOTO 0
IF settingsFile% = 0 THEN
    PRINT CONFIGFILE; " not found: built-in settings used."
ELSE
    status% = CfgRead%(settingsFile%)
    CLOSE #settingsFile%
    PRINT CfgMessage$
    IF status% = CFGBAD THEN Finish "Correct SEARCH.CFG and start again."
END IF

PRINT "Robot on "; Setting.ComPort; ": ";
status% = RobOpen%(Setting.ComPort)
IF status% = ROBOK THEN status% = RobSetLoad%(Setting.LoadOz)
IF status% = ROBOK THEN status% = RobRead%
IF status% <> ROBOK THEN
    PRINT "NO ANSWER"
    PRINT RobMessage$
    Finish "Switch the robot on, check its cable and its 9600 baud switch, and start again."
END IF
PRINT "answers."

PRINT "A/D card: ";
status% = AdcOpen%
IF status% <> ADCOK THEN
    PRINT "NOT FOUND"
    PRINT AdcMessage$
    Finish "The search needs the photoresistor on the A/D card (or the sensor bridge)."
END IF
PRINT "answers."

IF Calibrate% <> ROBOK THEN Finish "Calibration failed: " + RobMessage$
IF SelfTest% <> ADCOK THEN Finish "Sensor self-test failed: " + AdcMessage$

DO
    choice$ = AskKey$("Press a key to start the search.", "")
    started! = TIMER
    status% = RunSearch%(started!)
    IF status% <> ROBOK THEN
        ' Below the live screen, where the prompts go.
        LOCATE PROMPTROW - 1, 1
        PRINT "The search stopped: "; SwMessage$
        IF status% = ROBTIMEOUT OR status% = ROBBADREPLY THEN Finish "The robot stopped answering."
    END IF
    DO
        choice$ = AskKey$("S = search again, H = return home, Q = quit", "SHQ")
        IF choice$ = "H" THEN
            IF GoHome% = ROBOK THEN PRINT "The arm is at its home pose." ELSE PRINT "Could not go home: "; SwMessage$
        END IF
    LOOP WHILE choice$ = "H"
LOOP WHILE choice$ = "S"
Finish "Goodbye."

' OPEN of a missing SEARCH.CFG (error 53, "File not found") lands here.
NoSettingsFile:
    settingsFile% = 0
    RESUME NEXT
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
'==== LIB/SCANMAP.BAS: SUBs and FUNCTIONs ====

' Clears the screen below the title and draws the empty map with its
' elevation labels (left) and azimuth scale (below).
SUB MapDraw (azMin!, azMax!, elMin!, elMax!)
    DIM c%, r%, label$
    ScanMap.AzMin = azMin!
    ScanMap.ElMax = elMax!
    ScanMap.Cols = INT((azMax! - azMin!) / MAPAZSTEP) + 1
    ScanMap.Rows = INT((elMax! - elMin!) / MAPELSTEP) + 1
    IF ScanMap.Cols > MAPMAXCOLS THEN ScanMap.Cols = MAPMAXCOLS
    IF ScanMap.Rows > MAPMAXROWS THEN ScanMap.Rows = MAPMAXROWS
    FOR r% = 1 TO MAPMAXROWS
        FOR c% = 1 TO MAPMAXCOLS
            MapLevel(c%, r%) = 0
        NEXT c%
    NEXT r%
    FOR r% = MAPSTATUSROW TO 24
        LOCATE r%, 1
        PRINT SPACE$(MAPWIDTH);
    NEXT r%
    LOCATE MAPTOPROW - 1, 1
    PRINT "Elev.   Light seen over the reach shell (brighter: "; MID$(MAPSHADES, 2); ")";
    FOR r% = 1 TO ScanMap.Rows
        LOCATE MAPTOPROW + r% - 1, 1
        label$ = STR$(INT(elMax! - (r% - 1) * MAPELSTEP))
        PRINT RIGHT$("    " + label$, 4); " |"; SPACE$(ScanMap.Cols); "|";
    NEXT r%
    LOCATE MAPTOPROW + ScanMap.Rows, 1
    PRINT "Azim. "; STR$(INT(azMin!)); SPACE$(ScanMap.Cols - 8); STR$(INT(azMax!)); " degrees";
END SUB

' Shows level! (0 = dark, 1 = full scale) at shell point az!, el!; a cell
' keeps the brightest level it has seen.
SUB MapMark (az!, el!, level!)
    DIM c%, r%
    c% = INT((az! - ScanMap.AzMin) / MAPAZSTEP + .5) + 1
    r% = INT((ScanMap.ElMax - el!) / MAPELSTEP + .5) + 1
    IF c% < 1 OR c% > ScanMap.Cols OR r% < 1 OR r% > ScanMap.Rows THEN EXIT SUB
    IF level! <= MapLevel(c%, r%) THEN EXIT SUB
    MapLevel(c%, r%) = level!
    LOCATE MAPTOPROW + r% - 1, MAPLEFTCOL + c% - 1
    PRINT MapShade$(level!);
END SUB

' One line of message text under the map (replacing the last one).
SUB MapNote (text$)
    LOCATE MAPNOTEROW, 1
    PRINT LEFT$(text$ + SPACE$(MAPWIDTH), MAPWIDTH);
END SUB

' The character for level! (0 to 1).
FUNCTION MapShade$ (level!)
    DIM k%
    k% = INT(level! * (LEN(MAPSHADES) - 1) + .5) + 1
    IF k% < 1 THEN k% = 1
    IF k% > LEN(MAPSHADES) THEN k% = LEN(MAPSHADES)
    MapShade$ = MID$(MAPSHADES, k%, 1)
END FUNCTION

' The status block: what the search is doing, for how long, the best
' reading so far (converter counts above the dark level) and the hand.
SUB MapStatus (phase$, elapsed!, best!, az!, el!, radius!)
    LOCATE MAPSTATUSROW, 1
    PRINT LEFT$("Phase: " + phase$ + SPACE$(MAPWIDTH), 40);
    PRINT USING "Elapsed ###.# s   Best ####"; elapsed!; best!;
    LOCATE MAPSTATUSROW + 1, 1
    PRINT USING "Hand: azimuth ####.# deg  elevation ####.# deg  radius ##.# in"; az!; el!; radius!;
END SUB
'==== LIB/SEEKER.BAS: SUBs and FUNCTIONs ====

' The arcsine, which QBasic lacks, in degrees.  |s!| is clamped to 1.
FUNCTION SkArcSin! (s!)
    DIM c!
    c! = SkClamp!(s!, -1, 1)
    IF ABS(c!) >= 1 THEN
        SkArcSin! = 90 * SGN(c!)
    ELSE
        SkArcSin! = ATN(c! / SQR(1 - c! * c!)) * 180 / SKPI
    END IF
END FUNCTION

' How far a reading moves for a given ratio of light, against how far it
' moves at half the supply: 1 there and below, less above.  The cell feeds
' the input from the supply, with a load resistor to ground (Appendix C:
' no light gives zero volts), so the input is share! = Rload / (Rload +
' Rcell) of the supply, and a ratio of light moves it in proportion to
' share! * (1 - share!).  Once bright light has taken the cell's resistance
' far below the load's, the LEDs' whole bump is a few counts.
FUNCTION SkCellSlope! (share!)
    DIM s!
    s! = SkClamp!(share!, .5, 1)
    SkCellSlope! = 4 * s! * (1 - s!)
END FUNCTION

' x! kept within lo! to hi!.
FUNCTION SkClamp! (x!, lo!, hi!)
    IF x! < lo! THEN
        SkClamp! = lo!
    ELSEIF x! > hi! THEN
        SkClamp! = hi!
    ELSE
        SkClamp! = x!
    END IF
END FUNCTION

' The largest rise of readings first% to last% above an earlier one: the
' reading top! that stands most above the lowest reading before it,
' floorBefore! (the first such reading if two rise as much).  A series
' that only falls has top! = floorBefore! = its first reading.  SwMove%
' keeps the same figures as a sweep's readings come in.
SUB SkLargestRise (values!(), first%, last%, top!, floorBefore!)
    DIM k%, lowest!
    lowest! = values!(first%)
    top! = values!(first%)
    floorBefore! = values!(first%)
    FOR k% = first% + 1 TO last%
        IF values!(k%) < lowest! THEN lowest! = values!(k%)
        IF values!(k%) - lowest! > top! - floorBefore! THEN
            top! = values!(k%)
            floorBefore! = lowest!
        END IF
    NEXT k%
END SUB

' The elevation (degrees, about the shoulder) below which a point on the
' shell of radius reach! would be less than minHeight! above the table.
FUNCTION SkLowestElevation! (reach!, minHeight!, shoulderHeight!)
    SkLowestElevation! = SkArcSin!((minHeight! - shoulderHeight!) / reach!)
END FUNCTION

' The reading that stands highest above the straight line through the
' readings halfWidth% before and after it (all three smoothed over
' smooth% neighbours each side); that height is returned in height!.  It
' finds a broad, faint bump riding on room light that drifts steadily up
' or down, where SkProminentPeak% sees only the drift.  A window holding
' a step, or within SKSTEPSPAN readings of one (two readings SKSTEPSPAN
' apart differing by more than maxStep!: a lamp switched on, whose slow
' tail follows), is passed over, since a step's middle also stands above
' the line.  Returns first% with height! = 0 when no window fits.
FUNCTION SkDetrendedPeak% (values!(), first%, last%, halfWidth%, smooth%, maxStep!, height!)
    DIM k%, best%, h!, total#, reach%
    DIM sums#(first% - 1 TO last%), steps%(first% - 1 TO last% + SKSTEPSPAN)
    best% = first%
    height! = 0
    SkDetrendedPeak% = first%
    IF last% - first% < 2 * (halfWidth% + smooth%) OR halfWidth% <= SKSTEPSPAN THEN EXIT FUNCTION
    ' Running sums: of the readings (for the smoothed values) and of the
    ' steps found so far (for "no step in this window"; a true comparison
    ' is -1 in BASIC, so subtracting it counts a step).  The count runs
    ' on unchanged past the last reading, where the step test of a window
    ' near the end of the series would look.
    FOR k% = first% TO first% + SKSTEPSPAN - 1
        total# = total# + values!(k%)
        sums#(k%) = total#
    NEXT k%
    FOR k% = first% + SKSTEPSPAN TO last%
        total# = total# + values!(k%)
        sums#(k%) = total#
        steps%(k%) = steps%(k% - 1) - (ABS(values!(k%) - values!(k% - SKSTEPSPAN)) > maxStep!)
    NEXT k%
    FOR k% = last% + 1 TO last% + SKSTEPSPAN
        steps%(k%) = steps%(last%)
    NEXT k%
    ' Reading j%'s smoothed value is (sums#(j% + smooth%) - sums#(j% -
    ' smooth% - 1)) / (2 * smooth% + 1).  The window at k% reaches reach%
    ' readings either side of it, and its step test SKSTEPSPAN further.
    reach% = halfWidth% + smooth%
    FOR k% = first% + reach% TO last% - reach%
        IF steps%(k% + reach% + SKSTEPSPAN) = steps%(k% - reach% - 1) THEN
            h! = (2 * (sums#(k% + smooth%) - sums#(k% - smooth% - 1)) - (sums#(k% - halfWidth% + smooth%) - sums#(k% - reach% - 1)) - (sums#(k% + reach%) - sums#(k% + halfWidth% - smooth% - 1))) / (2 * (2 * smooth% + 1))
            IF h! > height! THEN
                height! = h!
                best% = k%
            END IF
        END IF
    NEXT k%
    SkDetrendedPeak% = best%
END FUNCTION

' The height SkDetrendedPeak% measures at reading k% alone: reading k%
' above the straight line through the readings halfWidth% before and
' after it, all three averaged over smooth% neighbours each side.  For a
' sweep still being read (SwTrendPassed%), where the running sums of the
' whole sweep would cost too much at every segment.  The readings k% -
' halfWidth% - smooth% to k% + halfWidth% + smooth% must exist.
FUNCTION SkTrendHeight! (values!(), k%, halfWidth%, smooth%)
    DIM j%, centre!, before!, after!
    FOR j% = -smooth% TO smooth%
        centre! = centre! + values!(k% + j%)
        before! = before! + values!(k% - halfWidth% + j%)
        after! = after! + values!(k% + halfWidth% + j%)
    NEXT j%
    SkTrendHeight! = (2 * centre! - before! - after!) / (2 * (2 * smooth% + 1))
END FUNCTION

' Light rising steeply to an end of a series that ends before it falls:
' the highest of readings first% to last%, when it lies within edge%
' readings of the last one (or, with fromStart%, of the first one) and
' stands at least least! above the lowest of the span% readings before
' it (after it, at the start).  Returns its index, with that rise in
' rise!; 0 when there is none.  Light that only slopes gently rises by
' less over span% readings, however far it goes in all.
FUNCTION SkEndPeak% (values!(), first%, last%, edge%, span%, least!, fromStart%, rise!)
    DIM k%, top%, from%, upTo%, lowest!
    SkEndPeak% = 0
    rise! = 0
    top% = first%
    FOR k% = first% + 1 TO last%
        IF values!(k%) > values!(top%) THEN top% = k%
    NEXT k%
    IF top% > last% - edge% THEN
        from% = top% - span%
        upTo% = top% - 1
    ELSEIF top% < first% + edge% AND fromStart% THEN
        from% = top% + 1
        upTo% = top% + span%
    ELSE
        EXIT FUNCTION
    END IF
    IF from% < first% THEN from% = first%
    IF upTo% > last% THEN upTo% = last%
    lowest! = values!(top%)
    FOR k% = from% TO upTo%
        IF values!(k%) < lowest! THEN lowest! = values!(k%)
    NEXT k%
    IF values!(top%) - lowest! < least! THEN EXIT FUNCTION
    rise! = values!(top%) - lowest!
    SkEndPeak% = top%
END FUNCTION

' Where readings first% to last% peak, as a fractional index.  The
' readings are first smoothed over 2 * halfWidth% + 1 neighbours (noise
' would otherwise pick a random sample near the top); the highest smoothed
' reading and its two neighbours are then fitted with a parabola, whose
' vertex lies between samples.  On a plateau (a clipped converter) the
' middle of the plateau is taken.
FUNCTION SkPeakIndex! (values!(), first%, last%, halfWidth%)
    DIM k%, best%, bestEnd%, top!, v!, left!, right!, mid!, curve!, shift!
    best% = first%
    top! = SkSmoothed!(values!(), first%, last%, first%, halfWidth%)
    bestEnd% = first%
    FOR k% = first% + 1 TO last%
        v! = SkSmoothed!(values!(), first%, last%, k%, halfWidth%)
        IF v! > top! THEN
            top! = v!
            best% = k%
            bestEnd% = k%
        ELSEIF v! = top! AND bestEnd% = k% - 1 THEN
            bestEnd% = k%
        END IF
    NEXT k%
    IF bestEnd% > best% THEN
        SkPeakIndex! = (best% + bestEnd%) / 2
        EXIT FUNCTION
    END IF
    IF best% = first% OR best% = last% THEN
        SkPeakIndex! = best%
        EXIT FUNCTION
    END IF
    left! = SkSmoothed!(values!(), first%, last%, best% - 1, halfWidth%)
    mid! = top!
    right! = SkSmoothed!(values!(), first%, last%, best% + 1, halfWidth%)
    curve! = left! - 2 * mid! + right!
    shift! = 0
    IF curve! < 0 THEN shift! = SkClamp!(.5 * (left! - right!) / curve!, -.5, .5)
    SkPeakIndex! = best% + shift!
END FUNCTION

' True once a sweep has clearly gone past a peak: the readings rose by at
' least minRise! from the lowest one before the top (floorBefore!) to the
' top, and the latest one has fallen back by dropShare! (0 to 1) of that
' rise.  The sweep keeps top!, floorBefore! and latest! up to date as it
' reads, so that this test costs nothing however long the sweep; it is
' used to end a sweep early instead of running on to the end of its range.
FUNCTION SkPeakPassed% (top!, floorBefore!, latest!, minRise!, dropShare!)
    DIM rise!
    rise! = top! - floorBefore!
    SkPeakPassed% = 0
    IF rise! >= minRise! THEN
        IF latest! <= top! - dropShare! * rise! THEN SkPeakPassed% = -1
    END IF
END FUNCTION

' The reading that stands out most: the one whose smaller drop, to the
' lowest reading before it and to the lowest after it, is largest (that
' drop is returned in prominence!).  A light seen in passing rises and
' falls again; room light that grows steadily as the hand turns towards
' the ceiling lamps only rises, so its highest reading, at the end of the
' sweep, has no drop after it and no prominence.  Returns first% with
' prominence! = 0 when no reading stands out at all.
FUNCTION SkProminentPeak% (values!(), first%, last%, prominence!)
    DIM k%, best%, low%, lowest!, drop!, lateBest%, late!
    ' Every reading up to the lowest of all has that one after it, so its
    ' smaller drop is the one to the lowest reading before it; every
    ' reading past it, the one to the lowest after it.  So after a pass
    ' that finds the lowest reading, one runs forward to it and one back
    ' to it from the end, each keeping its own lowest so far.  Of readings
    ' that stand out equally the first is taken: the backward pass keeps
    ' the last it meets (>=), and the forward pass wins a tie.
    low% = first%
    FOR k% = first% + 1 TO last%
        IF values!(k%) < values!(low%) THEN low% = k%
    NEXT k%
    best% = first%
    prominence! = 0
    lowest! = values!(first%)
    FOR k% = first% + 1 TO low%
        IF values!(k%) < lowest! THEN lowest! = values!(k%)
        drop! = values!(k%) - lowest!
        IF drop! > prominence! THEN
            prominence! = drop!
            best% = k%
        END IF
    NEXT k%
    late! = 0
    lowest! = values!(last%)
    FOR k% = last% - 1 TO low% + 1 STEP -1
        IF values!(k%) < lowest! THEN lowest! = values!(k%)
        drop! = values!(k%) - lowest!
        IF drop! >= late! THEN
            late! = drop!
            lateBest% = k%
        END IF
    NEXT k%
    IF late! > prominence! THEN
        prominence! = late!
        best% = lateBest%
    END IF
    SkProminentPeak% = best%
END FUNCTION

' Where along its move (0 = start pose, 1 = end pose) the arm was when
' the light of reading k% of n% reached the cell.  Reading k% is the mean
' of block k%, each blockSec! long, the first starting when the command
' was sent.  The arm starts moving leadSec! after that (the command's
' characters on the line, the controller's parsing, plus the cell's lag,
' which makes every reading show the light of a moment earlier) and has
' stopped tailSec! before the last block ends (the acknowledgment's
' characters).  The controller ramps its speed up and down symmetrically,
' so a linear map is exact at mid-move, where the search puts its peaks.
FUNCTION SkReadingFraction! (k%, n%, blockSec!, leadSec!, tailSec!)
    DIM moving!
    moving! = n% * blockSec! - leadSec! - tailSec!
    IF moving! <= 0 THEN
        SkReadingFraction! = 1
        EXIT FUNCTION
    END IF
    SkReadingFraction! = SkClamp!(((k% - .5) * blockSec! - leadSec!) / moving!, 0, 1)
END FUNCTION

' True when the rise jump! across the SKSTEPSPAN readings up to reading
' k% is a step of room light (SkRemoveSteps): the readings are flat over
' the 2 * SKSTEPSPAN before it and over the 2 * SKSTEPSPAN that start
' SKSTEPSPAN after it (past the slow tail of the cell's rise), changing by
' at most a quarter of the rise, and the level 2 * SKSTEPSPAN after it
' stands more than minJump! above the level before (a spike that falls
' back does not).  Needs readings k% - 3 * SKSTEPSPAN to k% + 3 * SKSTEPSPAN.
FUNCTION SkIsStep% (values!(), k%, jump!, minJump!)
    DIM before!, after!, moved!
    before! = values!(k% - SKSTEPSPAN) - values!(k% - 3 * SKSTEPSPAN)
    after! = values!(k% + 3 * SKSTEPSPAN) - values!(k% + SKSTEPSPAN)
    moved! = values!(k% + 2 * SKSTEPSPAN) - values!(k% - SKSTEPSPAN)
    SkIsStep% = ABS(before!) <= jump! / 4 AND ABS(after!) <= jump! / 4 AND moved! > minJump!
END FUNCTION

' Takes the steps of room light out of readings first% to last%, so that a
' lamp switched on during a sweep does not stand out as a peak.  A step is
' a rise of more than minJump! across SKSTEPSPAN readings with flat
' readings on either side (SkIsStep%).  The cell follows more light within
' a few readings, so a lamp switched on makes one, though the last fifth
' or so of the rise (on the worn bench's aged cell) comes over the next
' SKSTEPSPAN or two.  The LEDs' bump rises and falls over many readings
' (any short stretch of a flank has the slope going on before it or after
' it), and less light fades out as slowly as the cell forgets it, so
' neither makes one; only rises are looked at.  Of the positions along a
' step, the one with the largest rise is taken.  The step's height is the
' change from the reading before the jump to the one 2 * SKSTEPSPAN after
' it, slow tail included; the readings in between are set to the level
' before, and every later reading is lowered by the height.  steps% counts
' the steps.
SUB SkRemoveSteps (values!(), first%, last%, minJump!, steps%)
    DIM k%, best%, j%, jump!, bestJump!, height!, settled%, lastK%
    steps% = 0
    lastK% = last% - 3 * SKSTEPSPAN
    k% = first% + 3 * SKSTEPSPAN
    DO
        ' On to the next rise of more than minJump!.
        FOR j% = k% TO lastK%
            IF values!(j%) - values!(j% - SKSTEPSPAN) > minJump! THEN EXIT FOR
        NEXT j%
        IF j% > lastK% THEN EXIT DO
        ' The positions with a large rise run together: of those that
        ' are steps, the largest rise spans the whole of it.
        k% = j%
        best% = 0
        bestJump! = 0
        DO WHILE k% <= lastK%
            jump! = values!(k%) - values!(k% - SKSTEPSPAN)
            IF jump! <= minJump! THEN EXIT DO
            IF jump! > bestJump! THEN
                IF SkIsStep%(values!(), k%, jump!, minJump!) THEN
                    best% = k%
                    bestJump! = jump!
                END IF
            END IF
            k% = k% + 1
        LOOP
        IF best% > 0 THEN
            settled% = best% + 2 * SKSTEPSPAN
            height! = values!(settled%) - values!(best% - SKSTEPSPAN)
            FOR j% = best% - SKSTEPSPAN + 1 TO settled% - 1
                values!(j%) = values!(best% - SKSTEPSPAN)
            NEXT j%
            FOR j% = settled% TO last%
                values!(j%) = values!(j%) - height!
            NEXT j%
            steps% = steps% + 1
            k% = settled%
        END IF
        k% = k% + 1
    LOOP
END SUB

' Where a line of sight leaves the shell of radius reach! about the
' shoulder: its elevation there, in degrees.  The line starts across!
' inches out from the base axis and up! inches above the shoulder (a
' point inside the shell, in the arm's vertical plane) and climbs at
' pitch! degrees.  Beyond straight up or down it returns +-90.
FUNCTION SkSightElevation! (across!, up!, pitch!, reach!)
    DIM c#, s#, b#, q#, u#, outAcross#, outUp#
    c# = COS(pitch! * SKPI / 180)
    s# = SIN(pitch! * SKPI / 180)
    ' The distance u# along the line to the shell solves
    ' (across + u c)^2 + (up + u s)^2 = reach^2.
    b# = across! * c# + up! * s#
    q# = b# * b# - (CDBL(across!) * across! + CDBL(up!) * up! - CDBL(reach!) * reach!)
    IF q# < 0 THEN q# = 0
    u# = -b# + SQR(q#)
    outAcross# = across! + u# * c#
    outUp# = up! + u# * s#
    IF outAcross# <= 0 THEN
        SkSightElevation! = 90 * SGN(outUp#)
    ELSE
        SkSightElevation! = ATN(outUp# / outAcross#) * 180 / SKPI
    END IF
END FUNCTION

' Mean of the readings within halfWidth% of index k%, staying inside
' first% to last% (the window shrinks at the ends).
FUNCTION SkSmoothed! (values!(), first%, last%, k%, halfWidth%)
    DIM lo%, hi%, j%, total!
    lo% = k% - halfWidth%
    hi% = k% + halfWidth%
    IF lo% < first% THEN lo% = first%
    IF hi% > last% THEN hi% = last%
    FOR j% = lo% TO hi%
        total! = total! + values!(j%)
    NEXT j%
    SkSmoothed! = total! / (hi% - lo% + 1)
END FUNCTION

' A move whose base turns baseSteps& half-steps while the other joints
' move at most otherSteps&.  One @STEP runs every motor at one rate, the
' slowest joint's no-slip rate slowRate! (half-steps/s): with a load in
' the hand a lift is slow, and the base then turns slowly all the way.
' Two @STEPs, base and lift together until the lift is done and then the
' base alone at fastRate!, take otherSteps& / slowRate! + the rest /
' fastRate! + extraSec! (the second command and its start).  Returns the
' share of the base's turn for the first @STEP, otherSteps& / baseSteps&,
' when two are quicker, else 1 (one @STEP; also when nothing but the base
' moves, whose own rate is then the move's).
FUNCTION SkSplitShare! (baseSteps&, otherSteps&, slowRate!, fastRate!, extraSec!)
    DIM oneSec!, twoSec!
    SkSplitShare! = 1
    IF baseSteps& <= otherSteps& OR otherSteps& <= 0 OR slowRate! <= 0 OR fastRate! <= slowRate! THEN EXIT FUNCTION
    oneSec! = baseSteps& / slowRate!
    twoSec! = otherSteps& / slowRate! + (baseSteps& - otherSteps&) / fastRate! + extraSec!
    IF twoSec! < oneSec! THEN SkSplitShare! = otherSteps& / baseSteps&
END FUNCTION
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
'==== LIB/ADC.BAS: SUBs and FUNCTIONs ====

' Chooses the highest gain at which the signal is not clipped, leaving it
' set, and returns the average of samples% readings at that gain.
' ADCOVERLOAD: clipped even at gain 1 (average! then holds that reading).
FUNCTION AdcAutoGain% (samples%, average!)
    DIM gainCode%, status%
    FOR gainCode% = ADCMAXGAINCODE TO 0 STEP -1
        status% = AdcSetInput%(Adc.Channel, gainCode%)
        IF status% = ADCOK THEN status% = AdcReadAverage%(samples%, average!)
        IF status% <> ADCOVERLOAD THEN
            AdcAutoGain% = status%
            EXIT FUNCTION
        END IF
    NEXT gainCode%
    AdcAutoGain% = AdcFail%(ADCOVERLOAD, "The input is beyond the converter's range even at gain 1")
END FUNCTION

' One request to the sensor bridge; reply% gets the number it answers.
FUNCTION AdcBridgeAsk% (request$, reply%)
    DIM answer$, status%
    SerDiscard Adc.Bridge, AdcPending
    PRINT #Adc.Bridge, request$; CHR$(SERCR);
    status% = SerReadLine%(Adc.Bridge, AdcPending, ADCBRIDGESECONDS, answer$)
    IF status% = SERGARBLED THEN
        AdcBridgeAsk% = AdcFail%(ADCBRIDGEFAIL, "The sensor bridge on " + Adc.BridgeName + " sent a long stream without a CR: is it set to 9600 baud?")
        EXIT FUNCTION
    END IF
    IF status% <> SEROK THEN
        AdcBridgeAsk% = AdcFail%(ADCBRIDGEFAIL, "No answer from the sensor bridge on " + Adc.BridgeName + " to " + CHR$(34) + request$ + CHR$(34) + ": is the bench's stub running?")
        EXIT FUNCTION
    END IF
    answer$ = LTRIM$(RTRIM$(answer$))
    ' Only a plain number 0-4095 is an answer ("?" means the request was bad).
    IF answer$ = "" OR LEN(answer$) > ADCMAXREPLYLENGTH OR LTRIM$(STR$(VAL(answer$))) <> answer$ OR VAL(answer$) < 0 THEN
        AdcBridgeAsk% = AdcFail%(ADCBRIDGEFAIL, "The sensor bridge answered " + CHR$(34) + answer$ + CHR$(34) + " to " + CHR$(34) + request$ + CHR$(34))
        EXIT FUNCTION
    END IF
    reply% = VAL(answer$)
    AdcBridgeAsk% = ADCOK
END FUNCTION

' Turns the LEDs off and lets the bridge's port go.
SUB AdcClose
    DIM status%
    IF Adc.Ready THEN status% = AdcSetLeds%(LEDNONE)
    IF Adc.Bridge <> 0 THEN CLOSE #Adc.Bridge
    Adc.Bridge = 0
    Adc.Ready = 0
END SUB

' One conversion at the current channel and gain, exactly as Appendix C
' does it.  ADCOVERLOAD when the value sits at either end of the range.
FUNCTION AdcConvert% (value%)
    DIM staleLow%, polls%, status%
    IF NOT Adc.Ready THEN
        AdcConvert% = AdcFail%(ADCNOTOPEN, "The converter is not set up (AdcOpen% first)")
        EXIT FUNCTION
    END IF
    IF Adc.Bridge <> 0 THEN
        status% = AdcBridgeAsk%("A", value%)
        IF status% <> ADCOK THEN
            AdcConvert% = status%
            EXIT FUNCTION
        END IF
    ELSE
        ' Reading 770 starts the conversion; what it returns is the low
        ' byte of the previous one, so it is dropped.
        staleLow% = INP(ADCLOWPORT)
        WHILE INP(ADCCONTROLPORT) < ADCNOTBUSY
            polls% = polls% + 1
            IF polls% > ADCBUSYPOLLS THEN
                AdcConvert% = AdcFail%(ADCTIMEOUT, "The A/D converter at port" + STR$(ADCCONTROLPORT) + " stays busy")
                EXIT FUNCTION
            END IF
        WEND
        value% = ADCBYTE * (INP(ADCHIGHPORT) AND ADCHIGHMASK)
        value% = value% + INP(ADCLOWPORT)
    END IF
    IF value% <= ADCCLIPMARGIN OR value% >= ADCFULLSCALE - ADCCLIPMARGIN THEN
        AdcConvert% = AdcFail%(ADCOVERLOAD, "Reading" + STR$(value%) + " is at the end of the range (gain" + STR$(AdcGainFactor%(Adc.GainCode)) + ")")
    ELSE
        AdcConvert% = ADCOK
    END IF
END FUNCTION

' Records why a call failed and returns its code.
FUNCTION AdcFail% (code%, text$)
    AdcMessageText = text$
    AdcFail% = code%
END FUNCTION

' The gain a gain code selects: 1, 2, 4 or 8.
FUNCTION AdcGainFactor% (gainCode%)
    SELECT CASE gainCode%
        CASE 0
            AdcGainFactor% = 1
        CASE 1
            AdcGainFactor% = 2
        CASE 2
            AdcGainFactor% = 4
        CASE ELSE
            AdcGainFactor% = 8
    END SELECT
END FUNCTION

' Port C's bit for LED led% (1-4), 0 for any other number.
FUNCTION AdcLedBit% (led%)
    SELECT CASE led%
        CASE 1
            AdcLedBit% = LED1
        CASE 2
            AdcLedBit% = LED2
        CASE 3
            AdcLedBit% = LED3
        CASE 4
            AdcLedBit% = LED4
        CASE ELSE
            AdcLedBit% = 0
    END SELECT
END FUNCTION

' Turns LED led% (1-4) off, leaving the others as they are.
FUNCTION AdcLedOff% (led%)
    IF AdcLedBit%(led%) = 0 THEN
        AdcLedOff% = AdcFail%(ADCBADARGUMENT, "There are LEDs 1 to 4, not" + STR$(led%))
        EXIT FUNCTION
    END IF
    AdcLedOff% = AdcSetLeds%(Adc.Leds AND NOT AdcLedBit%(led%))
END FUNCTION

' Turns LED led% (1-4) on, leaving the others as they are.
FUNCTION AdcLedOn% (led%)
    IF AdcLedBit%(led%) = 0 THEN
        AdcLedOn% = AdcFail%(ADCBADARGUMENT, "There are LEDs 1 to 4, not" + STR$(led%))
        EXIT FUNCTION
    END IF
    AdcLedOn% = AdcSetLeds%(Adc.Leds OR AdcLedBit%(led%))
END FUNCTION

' Why the last call failed, in words.
FUNCTION AdcMessage$ ()
    AdcMessage$ = AdcMessageText
END FUNCTION

' Sets up the card (or the bridge named by LABSENSOR): checks that a card
' answers, then 8255 mode 147, LEDs off, channel 0 at gain 1.
FUNCTION AdcOpen% ()
    DIM bridge$, status%
    AdcClose
    Adc.RiseSeconds = ADCRISESECONDS
    Adc.FallSeconds = ADCFALLSECONDS
    bridge$ = UCASE$(LTRIM$(RTRIM$(ENVIRON$("LABSENSOR"))))
    IF bridge$ <> "" THEN
        IF bridge$ <> "COM1" AND bridge$ <> "COM2" THEN
            AdcOpen% = AdcFail%(ADCBADARGUMENT, "LABSENSOR must be COM1 or COM2 (or unset for the card), not " + bridge$)
            EXIT FUNCTION
        END IF
        Adc.Bridge = FREEFILE
        OPEN bridge$ + ADCBRIDGESETTINGS FOR RANDOM AS #Adc.Bridge
        Adc.BridgeName = bridge$
        AdcPending = ""
    END IF
    status% = AdcProbe%
    IF status% = ADCOK THEN status% = AdcPortOut%(PPICONTROLPORT, PPIMODELEDS)
    IF status% = ADCOK THEN
        Adc.Ready = -1
        status% = AdcSetLeds%(LEDNONE)
    END IF
    IF status% = ADCOK THEN status% = AdcSetInput%(0, 0)
    IF status% <> ADCOK THEN AdcClose
    AdcOpen% = status%
END FUNCTION

' Reads a byte from port% (through the bridge when there is one).
FUNCTION AdcPortIn% (port%, value%)
    IF Adc.Bridge <> 0 THEN
        AdcPortIn% = AdcBridgeAsk%("I" + STR$(port%), value%)
    ELSE
        value% = INP(port%)
        AdcPortIn% = ADCOK
    END IF
END FUNCTION

' Writes value% to port% (through the bridge when there is one).
FUNCTION AdcPortOut% (port%, value%)
    DIM reply%, status%
    IF Adc.Bridge <> 0 THEN
        status% = AdcBridgeAsk%("O" + STR$(port%) + "," + LTRIM$(STR$(value%)), reply%)
        IF status% = ADCOK AND reply% <> 1 THEN status% = AdcFail%(ADCBRIDGEFAIL, "The sensor bridge did not confirm a write to port" + STR$(port%))
        AdcPortOut% = status%
    ELSE
        OUT port%, value%
        AdcPortOut% = ADCOK
    END IF
END FUNCTION

' Is there a card at port 768?  Its channel and gain bits read back what
' was written.  With no card the bus floats and reads 255 (QB64 reads 0),
' so two different settings cannot both read back.
FUNCTION AdcProbe% ()
    DIM first%, second%, status%
    status% = AdcPortOut%(ADCCONTROLPORT, ADCPROBEA)
    IF status% = ADCOK THEN status% = AdcPortIn%(ADCCONTROLPORT, first%)
    IF status% = ADCOK THEN status% = AdcPortOut%(ADCCONTROLPORT, ADCPROBEB)
    IF status% = ADCOK THEN status% = AdcPortIn%(ADCCONTROLPORT, second%)
    IF status% <> ADCOK THEN
        AdcProbe% = status%
        EXIT FUNCTION
    END IF
    IF (first% AND ADCSETTINGSMASK) <> ADCPROBEA OR (second% AND ADCSETTINGSMASK) <> ADCPROBEB THEN
        AdcProbe% = AdcFail%(ADCNOCARD, "No A/D card at port" + STR$(ADCCONTROLPORT) + " (its settings read back as" + STR$(first%) + " and" + STR$(second%) + "): check the card, or set LABSENSOR to the sensor bridge's COM port")
        EXIT FUNCTION
    END IF
    AdcProbe% = ADCOK
END FUNCTION

' The average of samples% conversions.  ADCOVERLOAD if any was clipped
' (the average is still returned).
FUNCTION AdcReadAverage% (samples%, average!)
    DIM i%, value%, status%, total&, clipped%
    IF samples% < 1 THEN
        AdcReadAverage% = AdcFail%(ADCBADARGUMENT, "Average of at least one sample")
        EXIT FUNCTION
    END IF
    FOR i% = 1 TO samples%
        status% = AdcConvert%(value%)
        IF status% = ADCOVERLOAD THEN
            clipped% = -1
        ELSEIF status% <> ADCOK THEN
            AdcReadAverage% = status%
            EXIT FUNCTION
        END IF
        total& = total& + value%
    NEXT i%
    average! = total& / samples%
    IF clipped% THEN
        AdcReadAverage% = AdcFail%(ADCOVERLOAD, "Some of the" + STR$(samples%) + " readings were clipped (gain" + STR$(AdcGainFactor%(Adc.GainCode)) + ")")
    ELSE
        AdcReadAverage% = ADCOK
    END IF
END FUNCTION

' Synchronous detection: LEDs pattern% on, minus LEDs off, each averaged
' over samples% after the cell has settled.  Room light, which does not
' switch with the LEDs, cancels out.  The LEDs are left off.
FUNCTION AdcReadSync% (pattern%, samples%, sensed!)
    DIM lit!, dark!, status%, offStatus%
    status% = AdcSetLeds%(pattern%)
    IF status% = ADCOK THEN
        AdcWait Adc.RiseSeconds
        status% = AdcReadAverage%(samples%, lit!)
    END IF
    offStatus% = AdcSetLeds%(LEDNONE)
    IF status% = ADCOK THEN status% = offStatus%
    IF status% = ADCOK THEN
        AdcWait Adc.FallSeconds
        status% = AdcReadAverage%(samples%, dark!)
    END IF
    sensed! = lit! - dark!
    AdcReadSync% = status%
END FUNCTION

' Selects the multiplexer channel (0-7) and the gain code (0-3).
FUNCTION AdcSetInput% (channel%, gainCode%)
    DIM status%
    IF NOT Adc.Ready THEN
        AdcSetInput% = AdcFail%(ADCNOTOPEN, "The converter is not set up (AdcOpen% first)")
        EXIT FUNCTION
    END IF
    IF channel% < 0 OR channel% > ADCMAXCHANNEL OR gainCode% < 0 OR gainCode% > ADCMAXGAINCODE THEN
        AdcSetInput% = AdcFail%(ADCBADARGUMENT, "Channel must be 0 to 7 and gain code 0 to 3")
        EXIT FUNCTION
    END IF
    status% = AdcPortOut%(ADCCONTROLPORT, channel% + ADCGAINWEIGHT * gainCode%)
    IF status% = ADCOK THEN
        Adc.Channel = channel%
        Adc.GainCode = gainCode%
    END IF
    AdcSetInput% = status%
END FUNCTION

' Lights exactly the LEDs whose bits are set in pattern% (LED1 ... LED4).
FUNCTION AdcSetLeds% (pattern%)
    DIM status%
    IF NOT Adc.Ready THEN
        AdcSetLeds% = AdcFail%(ADCNOTOPEN, "The LED port is not set up (AdcOpen% first)")
        EXIT FUNCTION
    END IF
    IF (pattern% AND NOT LEDALL) <> 0 THEN
        AdcSetLeds% = AdcFail%(ADCBADARGUMENT, "LED patterns use bits 4 to 7 only, not" + STR$(pattern%))
        EXIT FUNCTION
    END IF
    status% = AdcPortOut%(PPIPORTC, pattern%)
    IF status% = ADCOK THEN Adc.Leds = pattern%
    AdcSetLeds% = status%
END FUNCTION

' A reading (or an average of them) in volts at the converter's input.
FUNCTION AdcVolts! (average!, gainCode%)
    AdcVolts! = (average! - ADCZEROVOLTS) / (ADCCOUNTSPERVOLT * AdcGainFactor%(gainCode%))
END FUNCTION

' Waits seconds! by TIMER (correct across midnight).  TIMER ticks 18.2
' times a second, so a wait is good to about 0.055 s.
SUB AdcWait (seconds!)
    DIM startTime!
    startTime! = TIMER
    DO
    LOOP WHILE ElapsedSince!(startTime!) < seconds!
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
'==== LIB/SETTINGS.BAS: SUBs and FUNCTIONs ====

' Stores one numeric setting; CFGBAD (and the message) if the name is
' unknown or the value out of range.
FUNCTION CfgApply% (nameText$, value!, lineNo%)
    CfgApply% = CFGOK
    SELECT CASE nameText$
        CASE "LOADOZ"
            IF value! < 0 OR value! > 16 THEN CfgApply% = CfgRangeError%(nameText$, 0, 16, lineNo%) ELSE Setting.LoadOz = value!
        CASE "GAIN"
            IF value! <> 1 AND value! <> 2 AND value! <> 4 AND value! <> 8 THEN
                CfgMessageText = "SEARCH.CFG line" + STR$(lineNo%) + ": GAIN must be 1, 2, 4 or 8"
                CfgApply% = CFGBAD
            ELSE
                Setting.Gain = value!
            END IF
        CASE "LEDS", "AZLEDS", "ELLEDS"
            IF value! < 16 OR value! > 240 OR (value! AND 15) <> 0 THEN
                CfgMessageText = "SEARCH.CFG line" + STR$(lineNo%) + ": " + nameText$ + " is a port C pattern from 16 to 240 (LED 1 = 128, LED 2 = 64, LED 3 = 32, LED 4 = 16)"
                CfgApply% = CFGBAD
            ELSEIF nameText$ = "LEDS" THEN
                Setting.Leds = value!
            ELSEIF nameText$ = "AZLEDS" THEN
                Setting.AzLeds = value!
            ELSE
                Setting.ElLeds = value!
            END IF
        CASE "REACH"
            IF value! < 12 OR value! > 17.8 THEN CfgApply% = CfgRangeError%(nameText$, 12, 17.8, lineNo%) ELSE Setting.Reach = value!
        CASE "MINHEIGHT"
            IF value! < 0 OR value! > 20 THEN CfgApply% = CfgRangeError%(nameText$, 0, 20, lineNo%) ELSE Setting.MinHeight = value!
        CASE "AZLIMIT"
            IF value! < 10 OR value! > 90 THEN CfgApply% = CfgRangeError%(nameText$, 10, 90, lineNo%) ELSE Setting.AzLimit = value!
        CASE "ELMAX"
            IF value! < 0 OR value! > 80 THEN CfgApply% = CfgRangeError%(nameText$, 0, 80, lineNo%) ELSE Setting.ElMax = value!
        CASE "SCANRADIUS"
            IF value! < 8.5 OR value! > 14 THEN CfgApply% = CfgRangeError%(nameText$, 8.5, 14, lineNo%) ELSE Setting.ScanRadius = value!
        CASE "SCANELEV"
            IF value! < -20 OR value! > 60 THEN CfgApply% = CfgRangeError%(nameText$, -20, 60, lineNo%) ELSE Setting.ScanElev = value!
        CASE "MINSIGNAL"
            IF value! < 2 OR value! > 2000 THEN CfgApply% = CfgRangeError%(nameText$, 2, 2000, lineNo%) ELSE Setting.MinSignal = value!
        CASE "CELLLAG"
            IF value! < 0 OR value! > .5 THEN CfgApply% = CfgRangeError%(nameText$, 0, .5, lineNo%) ELSE Setting.CellLag = value!
        CASE "FLICKERHZ"
            IF value! < 50 OR value! > 240 THEN CfgApply% = CfgRangeError%(nameText$, 50, 240, lineNo%) ELSE Setting.FlickerHz = value!
        CASE "FINESPEED"
            IF value! < 100 OR value! > 245 THEN CfgApply% = CfgRangeError%(nameText$, 100, 245, lineNo%) ELSE Setting.FineSpeed = value!
        CASE "TRAINSPEED"
            IF value! < 100 OR value! > 245 THEN CfgApply% = CfgRangeError%(nameText$, 100, 245, lineNo%) ELSE Setting.TrainSpeed = value!
        CASE ELSE
            CfgMessageText = "SEARCH.CFG line" + STR$(lineNo%) + ": unknown setting " + nameText$
            CfgMessageText = CfgMessageText + " (known: COMPORT LOADOZ GAIN LEDS AZLEDS ELLEDS REACH MINHEIGHT AZLIMIT ELMAX SCANRADIUS SCANELEV MINSIGNAL CELLLAG FLICKERHZ FINESPEED TRAINSPEED)"
            CfgApply% = CFGBAD
    END SELECT
END FUNCTION

' Every setting at its built-in value.
SUB CfgDefaults
    Setting.ComPort = "COM2"
    Setting.LoadOz = SETDEFLOADOZ
    Setting.Gain = SETDEFGAIN
    Setting.Leds = SETDEFLEDS
    Setting.AzLeds = SETDEFAZLEDS
    Setting.ElLeds = SETDEFELLEDS
    Setting.Reach = SETDEFREACH
    Setting.MinHeight = SETDEFMINHEIGHT
    Setting.AzLimit = SETDEFAZLIMIT
    Setting.ElMax = SETDEFELMAX
    Setting.ScanRadius = SETDEFSCANRADIUS
    Setting.ScanElev = SETDEFSCANELEV
    Setting.MinSignal = SETDEFMINSIGNAL
    Setting.CellLag = SETDEFCELLLAG
    Setting.FlickerHz = SETDEFFLICKERHZ
    Setting.FineSpeed = SETDEFFINESPEED
    Setting.TrainSpeed = SETDEFTRAINSPEED
    CfgMessageText = ""
END SUB

' Reads the settings file open as #fileNum% over the defaults (the caller
' opens it, because only module-level code can trap the error of a
' missing file).  CFGOK, or CFGBAD with CfgMessage$ naming the line.
FUNCTION CfgRead% (fileNum%)
    DIM lineNo%, text$, eq%, nameText$, valueText$, status%
    status% = CFGOK
    DO WHILE NOT EOF(fileNum%) AND status% = CFGOK
        LINE INPUT #fileNum%, text$
        lineNo% = lineNo% + 1
        text$ = LTRIM$(RTRIM$(text$))
        IF text$ <> "" AND LEFT$(text$, 1) <> "'" AND LEFT$(text$, 1) <> "#" THEN
            eq% = INSTR(text$, "=")
            IF eq% = 0 THEN
                CfgMessageText = "SEARCH.CFG line" + STR$(lineNo%) + ": expected NAME = value, found " + text$
                status% = CFGBAD
            ELSE
                nameText$ = UCASE$(RTRIM$(LEFT$(text$, eq% - 1)))
                valueText$ = UCASE$(LTRIM$(MID$(text$, eq% + 1)))
                IF nameText$ = "COMPORT" THEN
                    IF valueText$ = "COM1" OR valueText$ = "COM2" THEN
                        Setting.ComPort = valueText$
                    ELSE
                        CfgMessageText = "SEARCH.CFG line" + STR$(lineNo%) + ": COMPORT must be COM1 or COM2"
                        status% = CFGBAD
                    END IF
                ELSEIF valueText$ = "" OR VAL(valueText$) = 0 AND LEFT$(valueText$, 1) <> "0" AND LEFT$(valueText$, 1) <> "." THEN
                    CfgMessageText = "SEARCH.CFG line" + STR$(lineNo%) + ": " + nameText$ + " needs a number, not " + valueText$
                    status% = CFGBAD
                ELSE
                    status% = CfgApply%(nameText$, VAL(valueText$), lineNo%)
                END IF
            END IF
        END IF
    LOOP
    IF status% = CFGOK THEN CfgMessageText = "SEARCH.CFG read"
    CfgRead% = status%
END FUNCTION

' What the last CfgRead% found wrong, in words.
FUNCTION CfgMessage$ ()
    CfgMessage$ = CfgMessageText
END FUNCTION

' Records "NAME must lie between lo and hi" for line lineNo%.
FUNCTION CfgRangeError% (nameText$, lo!, hi!, lineNo%)
    CfgMessageText = "SEARCH.CFG line" + STR$(lineNo%) + ": " + nameText$ + " must lie between" + STR$(lo!) + " and" + STR$(hi!)
    CfgRangeError% = CFGBAD
END FUNCTION
'==== LIB/SWEEP.BAS: SUBs and FUNCTIONs ====

' Phase 3: the point is on the reach shell at (az!, el!).  Goes to a pose
' a little lower in azimuth and higher in elevation there, then to the
' point, so every joint ends moving the way it moved in the sweeps.
FUNCTION SwApproach% (az!, el!)
    DIM status%
    SwShow "approach"
    status% = SwGoTo%(az! - SWAPPROACHDEG, el! + SWAPPROACHDEG, Setting.Reach)
    IF status% = ROBOK THEN status% = SwGoTo%(az!, el!, Setting.Reach)
    SwApproach% = status%
END FUNCTION

' Empties the reading store for a new sweep.
SUB SwBegin
    Sweep.Count = 0
    Sweep.Segments = 0
    Sweep.Top = 0
    Sweep.TopAt = 0
    Sweep.Lowest = SWFULLSCALE
    Sweep.FloorBefore = 0
    Sweep.Latest = 0
    Sweep.StepJump = 0
    Sweep.TrendNext = 0
    Sweep.TrendAt = 0
    Sweep.TrendBest = 0
    Sweep.StepSeen = 0
    Sweep.StepScanned = 0
END SUB

' One reading: the mean of Sweep.BlockReads conversions, taken by
' AdcReadAverage%, the loop the self-test timed (MAIN.BAS), so that they
' last one flicker period.  A clipped conversion (the converter at the top
' of its range) is kept at its clipped value: a plateau, whose middle
' SkPeakIndex! takes for the peak.  Any other converter failure is
' SWSENSORFAIL.
FUNCTION SwBlock% (value!)
    DIM status%
    status% = AdcReadAverage%(Sweep.BlockReads, value!)
    IF status% = ADCOK OR status% = ADCOVERLOAD THEN
        SwBlock% = ROBOK
    ELSE
        SwMessageText = AdcMessage$
        SwBlock% = SWSENSORFAIL
    END IF
END FUNCTION

' Phase 2: from the first-light estimate (az!, el!), an azimuth sweep on
' the first climb shell (first light swept its elevation), then an
' azimuth and an elevation sweep on the second, each centred on the last
' estimate; the first shell sweeps the elevation again if the second
' shell's azimuth sweep sees no light.  Leaves the refined estimate in
' az!, el!.  confirmed% is false when the first shell's sweep saw no
' light (first light was fooled, by drifting room light, say) or the
' second shell still sees none after that (the light is lost: LEDs that
' died, say), and first light must go on.  The first shell's sweep must
' see the light stand out by counts! (MINSIGNAL after a row, less after
' SwLedLook%, which has told the LEDs' light from the room's).  Near the
' point the cell is near its top and the peak shows as a small rise in
' counts, so the second shell only has to see the light at all.
FUNCTION SwClimb% (az!, el!, counts!, confirmed%)
    DIM status%, seen%
    confirmed% = 0
    SwShow "climb 1 of 2"
    status% = SwCentred%(-1, az!, el!, Setting.Reach - SWCLIMBDEPTH1, SWCLIMBWIDTH1, ROBAUTOSPEED)
    IF status% = ROBOK AND SwStandsOut%(counts!) THEN
        confirmed% = -1
        SwShow "climb 2 of 2"
        status% = SwFineSweep%(-1, Setting.AzLeds, az!, el!, seen%)
        IF status% = ROBOK AND NOT seen% THEN
            ' No light at all on the last shell, at the azimuth the first
            ' shell has just found: the elevation first light gave is off
            ' (swept far to the side of the light, its peak can lie well
            ' above or below it).  The first shell sweeps it again.
            SwShow "climb 1 of 2: elevation"
            status% = SwCentred%(0, az!, el!, Setting.Reach - SWCLIMBDEPTH1, SWCLIMBWIDTH1, ROBAUTOSPEED)
            SwShow "climb 2 of 2"
            IF status% = ROBOK THEN status% = SwFineSweep%(-1, Setting.AzLeds, az!, el!, seen%)
            ' Still nothing: the light is lost, and first light goes on.
            IF status% = ROBOK AND NOT seen% THEN
                confirmed% = 0
                SwClimb% = SwLight%(Setting.Leds)
                EXIT FUNCTION
            END IF
        END IF
        IF status% = ROBOK THEN status% = SwFineSweep%(0, Setting.ElLeds, az!, el!, seen%)
        IF status% = ROBOK THEN status% = SwLight%(Setting.Leds)
    END IF
    SwClimb% = status%
END FUNCTION

' One climb sweep of +-halfWidth! degrees centred on (az!, el!) on the shell
' of radius radius!: along azimuth upwards when alongAzimuth%, otherwise
' along elevation downwards (the ways that keep the gear slack taken up).
' While its peak lies at an end, the sweep is moved there and repeated, up
' to SWRECENTRES times, and a narrower sweep than the first shell's
' further, while it still moves and sees light (SwSawLight%), until its
' centre has gone as far as the first shell's sweep could have been off
' (SWCLIMBWIDTH1 in all).  Leaves the peak's coordinate in az! or el!,
' kept inside the region searched.
FUNCTION SwCentred% (alongAzimuth%, az!, el!, radius!, halfWidth!, sp%)
    DIM tries%, status%, newAz!, newEl!, startAz!, startEl!, lastAz!, lastEl!
    startAz! = az!
    startEl! = el!
    DO
        lastAz! = az!
        lastEl! = el!
        IF alongAzimuth% THEN
            status% = SwLine%(az! - halfWidth!, el!, az! + halfWidth!, el!, radius!, sp%, newAz!, newEl!)
        ELSE
            status% = SwLine%(az!, el! + halfWidth!, az!, el! - halfWidth!, radius!, sp%, newAz!, newEl!)
        END IF
        IF status% <> ROBOK THEN
            SwCentred% = status%
            EXIT FUNCTION
        END IF
        IF alongAzimuth% THEN
            az! = SkClamp!(newAz!, -Setting.AzLimit, Setting.AzLimit)
        ELSE
            el! = SkClamp!(newEl!, SkLowestElevation!(Setting.Reach, Setting.MinHeight, KINSHOULDERHEIGHT), Setting.ElMax)
        END IF
        tries% = tries% + 1
        ' Inside by its readings, and not just at an end, where the arm
        ' turns from its approach and starts slowly.
        IF SwTopInside% AND ABS(newAz! - lastAz!) + ABS(newEl! - lastEl!) <= halfWidth! - SWEDGEDEG THEN EXIT DO
        IF tries% > SWRECENTRES THEN
            IF ABS(az! - startAz!) + ABS(el! - startEl!) >= SWCLIMBWIDTH1 - halfWidth! THEN EXIT DO
            IF az! = lastAz! AND el! = lastEl! THEN EXIT DO
            ' Further only towards light: room light alone goes nowhere.
            IF NOT SwSawLight% THEN EXIT DO
        END IF
    LOOP
    SwCentred% = ROBOK
END FUNCTION

' An elevation sweep's peak, as SwCleanPeak finds it.  A sweep that starts
' a few degrees above a point reads flat while the arm gets going and then
' climbs into the LEDs' bump so steeply that the rise can pass for a lamp
' switched on and be taken out, leaving nothing.  So when nothing is left
' once the steps are out, but the readings as taken rose by MINSIGNAL /
' SWELEVSHARE and fell back (SkPeakPassed%), that rise is the peak: the
' climb checks it, as it checks every first-light peak.
SUB SwElevationPeak (az!, el!)
    DIM rawTop!, rawAt%, rawFloor!, rawAz!, rawEl!
    rawTop! = Sweep.Top
    rawAt% = Sweep.TopAt
    rawFloor! = Sweep.FloorBefore
    rawAz! = az!
    rawEl! = el!
    SwLocate rawAz!, rawEl!
    SwCleanPeak az!, el!
    IF Sweep.Top - Sweep.FloorBefore >= Setting.MinSignal / SWELEVSHARE THEN EXIT SUB
    IF NOT SkPeakPassed%(rawTop!, rawFloor!, Sweep.Latest, Setting.MinSignal / SWELEVSHARE, SWDROPSHARE) THEN EXIT SUB
    Sweep.Top = rawTop!
    Sweep.TopAt = rawAt%
    Sweep.FloorBefore = rawFloor!
    az! = rawAz!
    el! = rawEl!
END SUB

' True when the current sweep's highest reading is among its first
' SKSTEPSPAN and its latest lies MINSIGNAL below it: its light has only
' fallen since it began, and is still low.  (SkEndPeak% from the start
' asks for the lowest reading instead of the latest, and so also fires
' on a row whose light dipped and is rising again towards the point.)
FUNCTION SwFellFromStart% ()
    DIM k%, top!
    SwFellFromStart% = 0
    IF Sweep.Count <= SKSTEPSPAN THEN EXIT FUNCTION
    FOR k% = 1 TO SKSTEPSPAN
        IF SwReading(k%) > top! THEN top! = SwReading(k%)
    NEXT k%
    FOR k% = SKSTEPSPAN + 1 TO Sweep.Count
        IF SwReading(k%) > top! THEN EXIT FUNCTION
    NEXT k%
    IF Sweep.Latest <= top! - Setting.MinSignal THEN SwFellFromStart% = -1
END FUNCTION

' A row whose light grows towards one of its ends and has not fallen back
' there: a point near the end's azimuth, but so far above or below the row
' that only its bump's flank is seen, and the row ends before the bump
' falls, so nothing is prominent.  In a room that is not bright the light
' changes by at most about 15 counts along a whole row, gently, and a
' bump's flank is steep.  So when the row's highest reading lies within
' SWTRENDDEG of an end and stands least! above the lowest reading in the
' 2 * SWTRENDDEG before it (SkEndPeak%), it is taken for the row's peak,
' and the function is true.  The start of a row counts only when
' fromStart%: at the start of a later row the cell may still glow from the
' sweeps before it (it forgets light in 250-600 ms), and that light too
' falls from the start.
FUNCTION SwEndPeak% (az!, el!, least!, fromStart%)
    DIM k%, edge%, rise!
    SwEndPeak% = 0
    IF Sweep.Count = 0 OR Sweep.Segments = 0 THEN EXIT FUNCTION
    edge% = SwTrendHalfWidth% + SWTRENDSMOOTH
    k% = SkEndPeak%(SwReading(), 1, Sweep.Count, edge%, 2 * edge%, least!, fromStart%, rise!)
    IF k% = 0 THEN EXIT FUNCTION
    SwTakePeak k%, rise!, az!, el!
    SwEndPeak% = -1
END FUNCTION

' The share of a sweep's rise (rise!) its light must fall back by to have
' passed its peak: SWDROPSHARE (SWRISEDROP for a sweep up from the row),
' but in a row in a bright room (Sweep.BrightRow) never more than
' MINSIGNAL.  There the aged cell forgets light in 500 ms and the room
' light drifts meanwhile, so a bump of 160 counts took most of the row to
' fall back by 40 %, and the hand then came all the way back.  This
' changes only rises of more than 2.5 times MINSIGNAL, and the room
' light's own humps along a row stand out by 30-44 counts.  In a room
' that is not bright the look up and down follows the row, and a slow
' cell must forget the peak first.
FUNCTION SwFallShare! (rise!)
    ' Sweep.Rising is -1 (true) during a sweep up from the row, else 0.
    SwFallShare! = SWDROPSHARE + Sweep.Rising * (SWDROPSHARE - SWRISEDROP)
    IF Sweep.BrightRow AND rise! > 0 THEN
        IF Setting.MinSignal < SWDROPSHARE * rise! THEN SwFallShare! = Setting.MinSignal / rise!
    END IF
END FUNCTION

' One sweep of the second climb shell, along azimuth upwards when
' alongAzimuth%, else along elevation downwards, with only the LEDs of
' pattern% lit: a pair on a line through the point across the sweep (for
' the azimuth sweep the LEDs above and below the point, for the elevation
' sweep those beside it).  Each of the two is off the point's line only
' along that line, so their light peaks on it across the sweep however
' unequal they are; all four would pull the peak towards the brightest,
' or away from one that has died (0.13 in at the point on the bench).  A
' pair that shows no light (both dead, or an array laid out otherwise)
' gets the sweep again with all the search's LEDs.  A pair gives only
' its share of the light, so it is asked for only its share of MINSIGNAL:
' with one of the two dead (the worn bench's LED 3, 25 s into each
' search) the live one still rose 15 counts where the bar for four was
' 19, and the four that swept again put the peak 0.4 degrees to the
' side, towards the brighter of the LEDs beside the point.  sawLight% is
' false when neither sweep saw light.
FUNCTION SwFineSweep% (alongAzimuth%, pattern%, az!, el!, sawLight%)
    DIM status%, radius!, startAz!, startEl!, least!
    radius! = Setting.Reach - SWCLIMBDEPTH2
    startAz! = az!
    startEl! = el!
    least! = Setting.MinSignal
    IF SwLedCount%(pattern%) < SwLedCount%(Setting.Leds) THEN least! = least! * SwLedCount%(pattern%) / SwLedCount%(Setting.Leds)
    status% = SwLight%(pattern%)
    IF status% = ROBOK THEN status% = SwCentred%(alongAzimuth%, az!, el!, radius!, SWCLIMBWIDTH2, Setting.FineSpeed)
    sawLight% = SwStandsOut%(least!)
    IF status% = ROBOK AND pattern% <> Setting.Leds AND NOT sawLight% THEN
        az! = startAz!
        el! = startEl!
        status% = SwLight%(Setting.Leds)
        IF status% = ROBOK THEN status% = SwCentred%(alongAzimuth%, az!, el!, radius!, SWCLIMBWIDTH2, Setting.FineSpeed)
        sawLight% = SwStandsOut%(Setting.MinSignal)
    END IF
    SwFineSweep% = status%
END FUNCTION

' Phase 1, for row row% (1 to SWROWS): an azimuth sweep at that row's
' elevation (odd rows towards +azimuth, even rows back), then an elevation
' sweep through its brightest azimuth on the first climb shell, down from
' above the highest point searched to the lowest the fingertip may go
' there.  found% is false when neither saw the light rise by MINSIGNAL.
FUNCTION SwFirstLight% (row%, found%, az!, el!)
    DIM status%, lowest!, rowEl!, fromAz!, toAz!, radius!, highEl!, lowEl!, looked%, floorEl!
    DIM seen%, margin!, fell%, passedAz!, passedEl!, passedRise!, above%, fromHome%
    found% = 0
    fromHome% = (row% = 1) AND Sweep.AtHome
    margin! = SWELEVMARGIN
    lowest! = SkLowestElevation!(Setting.Reach, Setting.MinHeight, KINSHOULDERHEIGHT)
    SELECT CASE row%
        CASE 1
            rowEl! = Setting.ScanElev
        CASE 2
            rowEl! = SWROWLOW
        CASE ELSE
            rowEl! = SWROWHIGH
            margin! = SWHIGHMARGIN
    END SELECT
    IF rowEl! > Setting.ElMax THEN rowEl! = Setting.ElMax
    IF rowEl! < lowest! THEN rowEl! = lowest!
    ' Rows and elevation sweeps reach past the region searched, so that a
    ' point at its edge shows as a rise and a fall, not just a rise.
    fromAz! = -SWBASEMAX
    toAz! = SWBASEMAX
    IF row% MOD 2 = 0 THEN SWAP fromAz!, toAz!
    SwShow "first light: to row" + STR$(row%)
    SwBegin
    IF fromHome% THEN
        ' From home the base turns through half its range on the way to
        ' the row's start: the sensor is read meanwhile, and a peak passed
        ' on the way (the hand rising from the table, so the room light
        ' only grows) saves the row.  Home counts as azimuth 0.
        Sweep.AtHome = 0
        Sweep.Az = 0
        Sweep.El = rowEl!
        status% = SwMove%(fromAz!, rowEl!, Setting.ScanRadius, 0, ROBAUTOSPEED, -1)
    ELSE
        status% = SwGoTo%(fromAz!, rowEl!, Setting.ScanRadius)
    END IF
    IF status% <> ROBOK THEN
        SwFirstLight% = status%
        EXIT FUNCTION
    END IF
    IF NOT SwPassedClean% THEN
        SwShow "first light: azimuth sweep" + STR$(row%)
        ' In a room that is not bright, a move that passed near the point
        ' but ended before its light fell back by SWDROPSHARE leaves the
        ' cell glowing into the row, whose light then only falls from its
        ' start and never rises and falls.  Such a row stops once it has
        ' fallen by MINSIGNAL (Sweep.FallStop), and the move's peak is the
        ' row's.
        fell% = 0
        IF fromHome% AND Sweep.Dark < SWLOOKDARK AND Sweep.Top - Sweep.FloorBefore >= Setting.MinSignal THEN
            IF Sweep.Top - Sweep.Latest >= Setting.MinSignal / SWFAINTSHARE THEN
                passedRise! = Sweep.Top - Sweep.FloorBefore
                SwLocate passedAz!, passedEl!
                fell% = -1
            END IF
        END IF
        status% = SwRowSweep%(toAz!, rowEl!, fell%)
        IF status% <> ROBOK THEN
            SwFirstLight% = status%
            EXIT FUNCTION
        END IF
        IF fell% THEN fell% = SwFellFromStart%
    ELSE
        ' The move from home stood for the row; if what it saw comes to
        ' nothing, the row is swept after all (SwRowAgain%).
        Sweep.MoveStood = -1
    END IF
    IF fell% THEN
        ' The row's light only fell from its start: the move passed the
        ' point, and the cell still glowed from it as the row began.  The
        ' move's rise counts as the row's, so the look may follow.
        az! = passedAz!
        Sweep.FloorBefore = Sweep.Top - passedRise!
        seen% = -1
    ELSE
        seen% = SwRowPeak%(fromHome%, az!, el!, margin!)
    END IF
    ' A row that stopped at a rise its peak tests then did not keep (or
    ' that a move passing a rise replaced) has not seen the rest of its
    ' azimuths: it goes on from where it stopped.
    DO WHILE NOT seen% AND ABS(Sweep.Az - toAz!) > SWEDGEDEG
        SwShow "first light: rest of row" + STR$(row%)
        ' The row is swept now: it need not be swept again.
        Sweep.MoveStood = 0
        status% = SwRowSweep%(toAz!, rowEl!, 0)
        IF status% <> ROBOK THEN
            SwFirstLight% = status%
            EXIT FUNCTION
        END IF
        seen% = SwRowPeak%(0, az!, el!, margin!)
    LOOP
    ' The rows reach past the region searched; the point lies inside it.
    az! = SkClamp!(az!, -Setting.AzLimit, Setting.AzLimit)
    IF NOT seen% THEN
        SwFirstLight% = ROBOK
        EXIT FUNCTION
    END IF

    ' The look tells roughly how far up or down the light is, so that the
    ' elevation sweep can be short.  In bright room light there is no
    ' look, but a clear row says the light is near it; after a faint row
    ' the sweep covers all.  A look brightest at its top sends the sweep up
    ' from the lowest place the look leaves for the point (SwSweepUp%).
    radius! = Setting.Reach - SWCLIMBDEPTH1
    floorEl! = SkLowestElevation!(radius!, Setting.MinHeight, KINSHOULDERHEIGHT)
    looked% = 0
    IF Sweep.Top - Sweep.FloorBefore >= Setting.MinSignal AND Sweep.Dark < SWLOOKDARK THEN
        status% = SwLook%(az!, rowEl!, highEl!, lowEl!, looked%, above%)
        IF status% = ROBOK AND above% THEN status% = SwSweepUp%(az!, el!, SkClamp!(lowEl!, rowEl! - SWLOOKMARGIN, Setting.ElMax), radius!, above%)
        IF status% <> ROBOK THEN
            SwFirstLight% = status%
            EXIT FUNCTION
        END IF
    END IF
    SwShow "first light: elevation sweep"
    IF Sweep.Top - Sweep.FloorBefore >= Setting.MinSignal / SWCLEARSHARE AND Sweep.Dark >= SWLOOKDARK THEN
        ' A bright room's clear row: the light lies near the row, and the
        ' short sweep from above it is checked the way a look's is.
        highEl! = rowEl! + SWCLEARSPAN + SWELEVMARGIN
        lowEl! = floorEl!
        looked% = highEl! < Setting.ElMax + margin!
    END IF
    IF looked% THEN
        status% = SwElevationSweep%(az!, highEl!, SkClamp!(lowEl!, floorEl!, highEl!), radius!)
        ' Not yet past the peak: the light lies lower still.
        IF status% = ROBOK AND Sweep.El > floorEl! AND NOT SwPassedClean% THEN
            status% = SwSweepTo%(az!, floorEl!, radius!, 0, ROBAUTOSPEED, SWSEGMENTDEG, -1)
        END IF
        IF status% <> ROBOK THEN
            SwFirstLight% = status%
            EXIT FUNCTION
        END IF
        SwElevationPeak az!, el!
        ' Brightest at the start, the light lies higher than the look said;
        ' no clear rise, the look was misled (room light, a reflection).
        IF Sweep.TopAt <= SWEDGE OR Sweep.Top - Sweep.FloorBefore < Setting.MinSignal / SWELEVSHARE THEN looked% = 0
        ' Steeper at its start than room light falls over a segment, and
        ' never as bright again: it began on the flank of a bump above,
        ' which has no prominence there (nothing before it to rise from),
        ' and the peak taken is a lesser one further down.
        IF SwFellFromStart% AND SwFirstFall! >= Setting.MinSignal THEN looked% = 0
    END IF
    IF NOT looked% AND NOT above% THEN
        status% = SwElevationSweep%(az!, Setting.ElMax + margin!, floorEl!, radius!)
        IF status% = ROBOK THEN
            SwElevationPeak az!, el!
            ' A point near ELMAX: the sweep began on its bump.
            IF margin! < SWHIGHMARGIN AND SwStartedOnBump% THEN
                status% = SwElevationSweep%(az!, Setting.ElMax + SWHIGHMARGIN, floorEl!, radius!)
                IF status% = ROBOK THEN SwElevationPeak az!, el!
            ELSEIF SwTopOnEarlyJump% THEN
                ' A lamp switched on as the sweep began: once more, in its light.
                status% = SwElevationSweep%(az!, Setting.ElMax + margin!, floorEl!, radius!)
                IF status% = ROBOK THEN SwElevationPeak az!, el!
            END IF
        END IF
        IF status% <> ROBOK THEN
            SwFirstLight% = status%
            EXIT FUNCTION
        END IF
    END IF
    ' In a bright room the cell is high on its curve, where the LEDs add
    ' few counts; a half-size rise will do here, since the climb checks it.
    IF Sweep.Top - Sweep.FloorBefore < Setting.MinSignal / SWELEVSHARE THEN
        SwFirstLight% = ROBOK
        EXIT FUNCTION
    END IF
    found% = -1
    SwFirstLight% = ROBOK
END FUNCTION

' True when an elevation sweep from SWELEVMARGIN above ELMAX, in a room
' that is not bright, began on the LEDs' bump: no clear rise, but a fall
' of MINSIGNAL over its first segment.  The bump on the 13 in shell is 7
' degrees wide at half height, so a point near ELMAX shows no rise before
' its top from there; the room light changes by about 25 counts over
' such a segment as the cell tilts from the ceiling lamps (lit lab).
FUNCTION SwStartedOnBump% ()
    SwStartedOnBump% = 0
    IF Sweep.Dark >= SWLOOKDARK THEN EXIT FUNCTION
    IF Sweep.Top - Sweep.FloorBefore >= Setting.MinSignal / SWELEVSHARE THEN EXIT FUNCTION
    SwStartedOnBump% = SwFirstFall! >= Setting.MinSignal
END FUNCTION

' True when the peak taken from the current sweep stands on a jump at its
' start: the light rose by half of the top's height over its first reading
' within SKSTEPSPAN readings that end by reading 3 * SKSTEPSPAN.  That is a
' lamp switched on as the sweep began: SkRemoveSteps cannot take out a step
' so early (it compares the levels 3 * SKSTEPSPAN readings either side of a
' rise), and the step's top passes for the LEDs' peak.  The LEDs cannot
' rise so fast there: the arm is still gathering speed, and a sweep from
' above ELMAX starts at least SWELEVMARGIN above the point, on the far
' foot of its bump.
FUNCTION SwTopOnEarlyJump% ()
    DIM k%, last%, rise!
    SwTopOnEarlyJump% = 0
    rise! = Sweep.Top - SwReading(1)
    IF rise! < Setting.MinSignal / SWELEVSHARE THEN EXIT FUNCTION
    last% = 3 * SKSTEPSPAN
    IF last% > Sweep.TopAt THEN last% = Sweep.TopAt
    FOR k% = SKSTEPSPAN + 1 TO last%
        IF SwReading(k%) - SwReading(k% - SKSTEPSPAN) >= rise! / 2 THEN
            SwTopOnEarlyJump% = -1
            EXIT FUNCTION
        END IF
    NEXT k%
END FUNCTION

' True when the current sweep's readings span MINSIGNAL (as SwRiseNear!
' scales it at their top): it saw the LEDs, wherever their peak lies.
FUNCTION SwSawLight% ()
    DIM k%, top!, bottom!
    SwSawLight% = 0
    IF Sweep.Count = 0 THEN EXIT FUNCTION
    top! = SwReading(1)
    bottom! = top!
    FOR k% = 2 TO Sweep.Count
        IF SwReading(k%) > top! THEN top! = SwReading(k%)
        IF SwReading(k%) < bottom! THEN bottom! = SwReading(k%)
    NEXT k%
    SwSawLight% = top! - bottom! >= SwRiseNear!(top!, Setting.MinSignal)
END FUNCTION

' How far the current sweep's light fell over its first segment (0 for a
' sweep of one segment).
FUNCTION SwFirstFall! ()
    SwFirstFall! = 0
    IF Sweep.Segments < 2 THEN EXIT FUNCTION
    SwFirstFall! = SwReading(1) - SwReading(SegFirst(2))
END FUNCTION

' First light's elevation sweep after a look that was brightest at its
' top: up from fromEl! (the lowest the look says the point can lie; the
' hand is near the row, below it) to SWHIGHMARGIN above ELMAX on the
' shell radius!, instead of down from there, which would first take the
' hand all the way up.  Its peak goes into az!, el!.  found% is set false
' when the sweep did not see the light rise and fall inside it (a top at
' either end, no clear rise, or light that only fell from the start: the
' short sweep's tests in SwFirstLight%, and the end, where a sweep up may
' stop on the bump): the whole sweep down follows.
FUNCTION SwSweepUp% (az!, el!, fromEl!, radius!, found%)
    DIM status%
    SwShow "first light: elevation sweep"
    Sweep.Rising = -1
    status% = SwElevationSweep%(az!, fromEl!, Setting.ElMax + SWHIGHMARGIN, radius!)
    Sweep.Rising = 0
    SwSweepUp% = status%
    found% = 0
    IF status% <> ROBOK THEN EXIT FUNCTION
    SwElevationPeak az!, el!
    IF Sweep.TopAt <= SWEDGE OR Sweep.TopAt > Sweep.Count - SWEDGE THEN EXIT FUNCTION
    IF Sweep.Top - Sweep.FloorBefore < Setting.MinSignal / SWELEVSHARE THEN EXIT FUNCTION
    IF SwFellFromStart% AND SwFirstFall! >= Setting.MinSignal THEN EXIT FUNCTION
    found% = -1
END FUNCTION

' An elevation sweep of first light on the shell radius!: to (az!,
' fromEl!) unsampled, then sampled to toEl! (down, or up when toEl! is
' the higher), stopping once past the peak.
FUNCTION SwElevationSweep% (az!, fromEl!, toEl!, radius!)
    DIM status%
    status% = SwGoTo%(az!, fromEl!, radius!)
    IF status% = ROBOK THEN
        SwBegin
        status% = SwSweepTo%(az!, toEl!, radius!, 0, ROBAUTOSPEED, SWSEGMENTDEG, -1)
    END IF
    SwElevationSweep% = status%
END FUNCTION

' Moves the hand to shell pose (az!, el!, radius!) at the fastest safe
' speed, without reading the sensor.
FUNCTION SwGoTo% (az!, el!, radius!)
    SwGoTo% = SwMove%(az!, el!, radius!, 0, ROBAUTOSPEED, 0)
END FUNCTION

' Sets up the sweeps: the search's start (a TIMER value, for the status
' line), the conversions per reading and the seconds a reading takes (from
' the self-test), and the dark reading (for the map's scale).  The hand
' must be at its home registers, which are not on any shell: the first
' move is computed from the registers alone.
SUB SwInit (searchStart!, blockReads%, blockSec!, dark!)
    Sweep.Started = searchStart!
    Sweep.BlockReads = blockReads%
    Sweep.BlockSec = blockSec!
    Sweep.TotalBlocks = 0
    Sweep.TotalSec = 0
    Sweep.Dark = dark!
    Sweep.Best = 0
    Sweep.Doubted = 0
    Sweep.AtHome = -1
    Sweep.MoveStood = 0
    SwMessageText = ""
    SwBegin
END SUB

' True when the current sweep's top reading lies inside the sweep and
' stands counts! (as SwRiseNear! scales it) above the lowest reading on
' at least one side of it.  A sweep centred near the light may start on
' its flank, so one side is enough; room light that only grows has its
' top at an end.  Both sides are measured here: SwPeak's FloorBefore
' holds the smaller of the two.
FUNCTION SwStandsOut% (counts!)
    DIM least!
    SwStandsOut% = 0
    IF NOT SwTopInside% THEN EXIT FUNCTION
    least! = SwRiseNear!(Sweep.Top, counts!)
    IF Sweep.Top - SwLowest!(1, Sweep.TopAt - 1) >= least! THEN SwStandsOut% = -1
    IF Sweep.Top - SwLowest!(Sweep.TopAt + 1, Sweep.Count) >= least! THEN SwStandsOut% = -1
END FUNCTION

' The lowest of the current sweep's readings first% to last%, or its top
' if none is lower (or the range is empty).
FUNCTION SwLowest! (first%, last%)
    DIM k%, lowest!
    lowest! = Sweep.Top
    FOR k% = first% TO last%
        IF SwReading(k%) < lowest! THEN lowest! = SwReading(k%)
    NEXT k%
    SwLowest! = lowest!
END FUNCTION

' Of the readings within SKSTEPSPAN of reading k%, the one where a step
' of room light (SkIsStep%) rises most, the place SkRemoveSteps would
' take for it; k% itself if none qualifies.
FUNCTION SwStepNear% (k%)
    DIM j%, best%, jump!, bestJump!
    best% = k%
    FOR j% = k% - SKSTEPSPAN TO k% + SKSTEPSPAN
        IF j% > 3 * SKSTEPSPAN AND j% + 3 * SKSTEPSPAN <= Sweep.Count THEN
            jump! = SwReading(j%) - SwReading(j% - SKSTEPSPAN)
            IF jump! > bestJump! THEN
                IF SkIsStep%(SwReading(), j%, jump!, Setting.MinSignal) THEN
                    best% = j%
                    bestJump! = jump!
                END IF
            END IF
        END IF
    NEXT j%
    SwStepNear% = best%
END FUNCTION

' True when the current sweep was brightest at its start, give or take
' MINSIGNAL: its top stands less than MINSIGNAL above every reading
' before it, and its latest reading lies MINSIGNAL below it.
FUNCTION SwTopAtStart% ()
    SwTopAtStart% = 0
    IF Sweep.Top - SwLowest!(1, Sweep.TopAt - 1) >= Setting.MinSignal THEN EXIT FUNCTION
    IF Sweep.Top - Sweep.Latest >= Setting.MinSignal THEN SwTopAtStart% = -1
END FUNCTION

' True when the current sweep's top reading lies more than SWEDGE readings
' from either end and stands MINSIGNAL / SWFAINTSHARE (as SwRiseNear!
' scales it) above the lowest reading before it and above its last
' reading, so that the peak cannot lie beyond the sweep.  A sweep that
' starts on the far side of the light falls from its first reading, but
' the arm starts slowly and the readings are noisy, so its top may be a
' few readings in; the margin keeps that from counting as inside.  The
' lowest reading before the top, not the first: a slow cell that saw the
' light on the move to the sweep's start still glows there, and its
' readings fall before the light rises to the top.
FUNCTION SwTopInside% ()
    DIM margin!
    SwTopInside% = 0
    IF Sweep.TopAt <= SWEDGE OR Sweep.TopAt > Sweep.Count - SWEDGE THEN EXIT FUNCTION
    margin! = SwRiseNear!(Sweep.Top, Setting.MinSignal / SWFAINTSHARE)
    IF Sweep.Top - SwLowest!(1, Sweep.TopAt - 1) >= margin! AND Sweep.Top - SwReading(Sweep.Count) >= margin! THEN SwTopInside% = -1
END FUNCTION

' How many of the four LEDs port C pattern pattern% lights.
FUNCTION SwLedCount% (pattern%)
    DIM count%
    IF pattern% AND LED1 THEN count% = count% + 1
    IF pattern% AND LED2 THEN count% = count% + 1
    IF pattern% AND LED3 THEN count% = count% + 1
    IF pattern% AND LED4 THEN count% = count% + 1
    SwLedCount% = count%
END FUNCTION

' Lights the LEDs of port C pattern pattern%; SWSENSORFAIL (with the
' card's message) if the card does not take it.
FUNCTION SwLight% (pattern%)
    IF AdcSetLeds%(pattern%) = ADCOK THEN
        SwLight% = ROBOK
    ELSE
        SwMessageText = AdcMessage$
        SwLight% = SWSENSORFAIL
    END IF
END FUNCTION

' The last look before the search gives up, where the hand is (at the end
' of the last row, an end of the region searched).  A point at a corner
' of the region, far along the row and far above it, adds only a faint
' bump that rides on the room light's own rise towards the row's end
' (drift, and the ceiling lamps), and in a bright room no row takes that
' for light.  A synchronous read (SwSyncRead%) takes the room light out
' and leaves the LEDs' own light.  If that falls short of MINSIGNAL /
' SWFAINTSHARE and a row of this search in a bright room rose at a place
' its drift test did not keep (SwDoubt), the hand goes to the highest
' such rise and asks again: a point's bump and the room light's humps
' look alike along a row, but only the point's goes out with the LEDs.
' Short of the bar still, SwLedRow% reads along the high row.  Once a
' read reaches the bar, an elevation sweep from the top there
' follows, as after a row; found% is true when it saw the light rise.
' The LEDs' light being known for theirs, the climb then asks its first
' shell for half of MINSIGNAL (SWELEVSHARE), as first light's elevation
' sweep does.
FUNCTION SwLedLook% (found%, az!, el!)
    DIM status%, sensed!, radius!, floorEl!
    found% = 0
    SwShow "first light: LEDs on and off"
    status% = SwSyncRead%(sensed!)
    IF status% = ROBOK AND sensed! < Setting.MinSignal / SWFAINTSHARE AND Sweep.Doubted THEN
        Sweep.Doubted = 0
        SwShow "first light: LEDs at row's rise"
        status% = SwGoTo%(Sweep.DoubtAz, Sweep.DoubtEl, Setting.ScanRadius)
        IF status% = ROBOK THEN status% = SwSyncRead%(sensed!)
    END IF
    IF status% = ROBOK AND sensed! < Setting.MinSignal / SWFAINTSHARE THEN status% = SwLedRow%(sensed!)
    SwLedLook% = status%
    IF status% <> ROBOK OR sensed! < Setting.MinSignal / SWFAINTSHARE THEN EXIT FUNCTION
    az! = SkClamp!(Sweep.Az, -Setting.AzLimit, Setting.AzLimit)
    SwShow "first light: elevation sweep"
    radius! = Setting.Reach - SWCLIMBDEPTH1
    floorEl! = SkLowestElevation!(radius!, Setting.MinHeight, KINSHOULDERHEIGHT)
    status% = SwElevationSweep%(az!, Setting.ElMax + SWHIGHMARGIN, floorEl!, radius!)
    SwLedLook% = status%
    IF status% <> ROBOK THEN EXIT FUNCTION
    SwElevationPeak az!, el!
    found% = Sweep.Top - Sweep.FloorBefore >= Setting.MinSignal / SWELEVSHARE
END FUNCTION

' The last resort before the search parks: SWROWLOOKS synchronous reads
' along the high row (SWROWHIGH), each in the middle of its share of the
' region's azimuths (-64, -32, 0, 32 and 64 degrees for AZLIMIT 80), the
' end nearer the hand first.  No point is more than 16 degrees of
' azimuth from a look, and one 10 degrees above the row still lights the
' cell 20 degrees to its side (the worn bench: 14 lux at its azimuth,
' 9-10 lux 20-25 degrees off, an image in a mirror included), so a look
' falls on the light that the room light's humps along the row hid.
' The hand ends at the best look's azimuth, moved towards the better of
' its neighbours by the parabola through the three (SkPeakIndex! with no
' smoothing); sensed! is the best look's light.
FUNCTION SwLedRow% (sensed!)
    DIM status%, k%, rowEl!, stepAz!, firstAz!, lights!(SWROWLOOKS - 1)
    SwShow "first light: LEDs along row" + STR$(SWROWS)
    rowEl! = SkClamp!(SWROWHIGH, SkLowestElevation!(Setting.Reach, Setting.MinHeight, KINSHOULDERHEIGHT), Setting.ElMax)
    stepAz! = 2 * Setting.AzLimit / SWROWLOOKS
    IF Sweep.Az > 0 THEN stepAz! = -stepAz!
    firstAz! = -SGN(stepAz!) * Setting.AzLimit + stepAz! / 2
    FOR k% = 0 TO SWROWLOOKS - 1
        status% = SwGoTo%(firstAz! + k% * stepAz!, rowEl!, Setting.ScanRadius)
        IF status% = ROBOK THEN status% = SwSyncRead%(lights!(k%))
        IF status% <> ROBOK THEN
            SwLedRow% = status%
            EXIT FUNCTION
        END IF
        IF k% = 0 OR lights!(k%) > sensed! THEN sensed! = lights!(k%)
    NEXT
    SwLedRow% = SwGoTo%(firstAz! + SkPeakIndex!(lights!(), 0, SWROWLOOKS - 1, 0) * stepAz!, rowEl!, Setting.ScanRadius)
END FUNCTION

' The LEDs' own light where the hand stands, in counts (AdcReadSync%: the
' LEDs on, the mean of SWLEDBLOCKS readings' conversions, then off, the
' mean again; the LEDs are lit again afterwards).  A clipped reading still
' tells the LEDs' light apart.
FUNCTION SwSyncRead% (sensed!)
    DIM status%
    status% = AdcReadSync%(Setting.Leds, SWLEDBLOCKS * Sweep.BlockReads, sensed!)
    IF status% = ADCOK OR status% = ADCOVERLOAD THEN
        SwSyncRead% = SwLight%(Setting.Leds)
    ELSE
        SwMessageText = AdcMessage$
        SwSyncRead% = SWSENSORFAIL
    END IF
END FUNCTION

' Keeps a row's rise that a bright room's drift test did not keep, if it
' is this search's highest so far, for SwLedLook% (SwInit forgets it).
SUB SwDoubt (rise!, az!, el!)
    IF Sweep.Doubted AND rise! <= Sweep.DoubtRise THEN EXIT SUB
    Sweep.Doubted = -1
    Sweep.DoubtRise = rise!
    Sweep.DoubtAz = az!
    Sweep.DoubtEl = el!
END SUB

' One climb sweep: to the start pose, then a single sampled segment to the
' end pose.  Returns the peak's pose in az!, el!.
FUNCTION SwLine% (fromAz!, fromEl!, toAz!, toEl!, radius!, sp%, az!, el!)
    DIM status%
    ' Keep off the base's end stops and inside the region searched.
    fromAz! = SkClamp!(fromAz!, -SWBASEMAX, SWBASEMAX)
    toAz! = SkClamp!(toAz!, -SWBASEMAX, SWBASEMAX)
    fromEl! = SkClamp!(fromEl!, SWELEVMIN, Setting.ElMax + SWELEVMARGIN)
    toEl! = SkClamp!(toEl!, SWELEVMIN, Setting.ElMax + SWELEVMARGIN)
    status% = SwGoTo%(fromAz!, fromEl!, radius!)
    IF status% <> ROBOK THEN
        SwLine% = status%
        EXIT FUNCTION
    END IF
    SwBegin
    status% = SwSweepTo%(toAz!, toEl!, radius!, 0, sp%, 0, 0)
    IF status% = ROBOK THEN SwPeak az!, el!, 0
    SwLine% = status%
END FUNCTION

' Why the last call failed, or what the search noticed, in words.
FUNCTION SwMessage$ ()
    SwMessage$ = SwMessageText
END FUNCTION

' First light's look up and down, on the SCANRADIUS shell at elevation
' el! near the row's peak peakAz! (where the row ended, SWLOOKAWAY):
' the wrist alone tilts the hand from up to down (it turns about four
' times faster per degree than the shoulder and elbow can move the hand
' up or down), and the cell sees most light when it looks about at the
' LEDs.  The line of sight of the brightest look meets the reach shell at
' an elevation sight; tilting also carries the cell further into the
' LEDs' beam, which puts that place beyond the point, so the point lies
' between SWLOOKSHARE of the way from el! to it and the place itself.
' Returns that range (with SWLOOKMARGIN) in highEl!, lowEl!; looked% is
' false when the brightest look lay at an end or did not stand out.
' above% is true when the look was brightest at its top and its light
' then fell (SwTopAtStart%), or grew all the way up: the light lies
' higher than the look sees, at least as high as lowEl! (SWLOOKSHARE of
' the way to where the top look's line of sight meets the reach shell,
' less SWLOOKMARGIN).
FUNCTION SwLook% (peakAz!, el!, highEl!, lowEl!, looked%, above%)
    DIM target AS StepRecord, pose AS PoseRecord
    DIM status%, topTilt!, bottomTilt!, az!, lookEl!, sight!, near!
    looked% = 0
    az! = SkClamp!(Sweep.Az, peakAz! - SWLOOKAWAY, peakAz! + SWLOOKAWAY)
    topTilt! = SwTiltLimit!(az!, el!, SWLOOKUP)
    bottomTilt! = SwTiltLimit!(az!, el!, SWLOOKDOWN)
    SwLook% = ROBOK
    IF topTilt! = 0 OR bottomTilt! = 0 THEN EXIT FUNCTION
    SwShow "first light: look up and down"
    ' Looking up first, where the hand is: light that only grows all the
    ' way up lies higher than the look can see, and there is no look down.
    ' When the row ended far beyond its peak, the wrist tilts up on the way
    ' back, unread.
    IF az! <> Sweep.Az THEN
        status% = SwMove%(az!, el!, Setting.ScanRadius, topTilt!, ROBAUTOSPEED, 0)
    ELSE
        SwBegin
        status% = SwSweepTo%(az!, el!, Setting.ScanRadius, topTilt!, ROBAUTOSPEED, 0, 0)
        IF status% = ROBOK THEN
            SwPeak az!, lookEl!, 0
            above% = Sweep.TopAt > Sweep.Count - SWEDGE AND Sweep.Top - Sweep.FloorBefore >= Setting.MinSignal / SWFAINTSHARE
        END IF
    END IF
    IF status% = ROBOK AND NOT above% THEN
        SwBegin
        status% = SwSweepTo%(az!, el!, Setting.ScanRadius, bottomTilt!, ROBAUTOSPEED, SWLOOKSEGDEG, -1)
        ' Room light also changes with the tilt (the ceiling lamps are
        ' above): the LEDs must stand out by MINSIGNAL, as in the row.  A
        ' look taken to the side of the point may see its light only grow
        ' by less than that towards the top, and fall far below it: the
        ' light is higher still.
        IF status% = ROBOK THEN
            SwPeak az!, lookEl!, -1
            above% = SwTopAtStart%
            IF NOT above% AND (NOT SwTopInside% OR Sweep.Top - Sweep.FloorBefore < Setting.MinSignal) THEN EXIT FUNCTION
        END IF
    END IF
    IF status% <> ROBOK THEN
        SwLook% = status%
        EXIT FUNCTION
    END IF
    status% = SwTargetFor%(az!, el!, Setting.ScanRadius, target)
    IF status% = ROBOK THEN status% = SwTilted%(Sweep.PeakTilt, target)
    IF status% <> ROBOK THEN EXIT FUNCTION
    KinForward target, KINROLLARM, pose
    sight! = SkSightElevation!(SQR(pose.X * pose.X + pose.Y * pose.Y), pose.Z - KINSHOULDERHEIGHT, pose.Pitch, Setting.Reach)
    near! = el! + SWLOOKSHARE * (sight! - el!)
    IF above% THEN
        lowEl! = near! - SWLOOKMARGIN
        EXIT FUNCTION
    END IF
    IF sight! > near! THEN
        highEl! = sight! + SWLOOKMARGIN
        lowEl! = near! - SWLOOKMARGIN
    ELSE
        highEl! = near! + SWLOOKMARGIN
        lowEl! = sight! - SWLOOKMARGIN
    END IF
    highEl! = SkClamp!(highEl!, SWELEVMIN, Setting.ElMax + SWELEVMARGIN)
    looked% = -1
END FUNCTION

' Moves to shell pose (az!, el!, radius!), the hand tilted by tilt! degrees
' (SwTilted%; 0 along the radius), at speed code sp% (or the fastest
' safe speed, ROBAUTOSPEED; never faster than that).  With sampling% the
' converter is read while the arm moves and the move becomes the next
' segment of the current sweep (or two segments, when a loaded arm's slow
' lift and long base turn are quicker as two @STEPs).
FUNCTION SwMove% (az!, el!, radius!, tilt!, sp%, sampling%)
    DIM target AS StepRecord, moveSteps AS StepRecord, baseOnly AS StepRecord, others AS StepRecord
    DIM status%, readStatus%, speed%, safe%, segNo%, value!, started!, seconds!, blocks%, share!
    status% = SwTargetFor%(az!, el!, radius!, target)
    IF status% = ROBOK AND tilt! <> 0 THEN status% = SwTilted%(tilt!, target)
    IF status% <> ROBOK THEN
        SwMove% = status%
        EXIT FUNCTION
    END IF
    moveSteps.J1 = target.J1 - RobotAt.J1
    moveSteps.J2 = target.J2 - RobotAt.J2
    moveSteps.J3 = target.J3 - RobotAt.J3
    moveSteps.J4 = target.J4 - RobotAt.J4
    moveSteps.J5 = target.J5 - RobotAt.J5
    moveSteps.J6 = target.J6 - RobotAt.J6
    safe% = RobSafeSpeed%(moveSteps)
    speed% = safe%
    IF sp% <> ROBAUTOSPEED AND sp% < safe% THEN speed% = sp%
    ' With a load in the hand a lift is slow, and one @STEP would turn the
    ' base at the lift's speed all the way: base and lift go together until
    ' the lift is done, then the base alone at its own speed.
    IF sp% = ROBAUTOSPEED AND moveSteps.J1 <> 0 AND (moveSteps.J2 <> 0 OR moveSteps.J3 <> 0) THEN
        baseOnly.J1 = moveSteps.J1
        others = moveSteps
        others.J1 = 0
        share! = SkSplitShare!(ABS(moveSteps.J1), RobLongestSteps&(others), RobStepRate!(safe%), RobStepRate!(RobSafeSpeed%(baseOnly)), SWSPLITSEC)
        IF share! < 1 THEN
            status% = SwMove%(Sweep.Az + share! * (az! - Sweep.Az), el!, radius!, tilt!, sp%, sampling%)
            IF status% = ROBOK THEN status% = SwMove%(az!, el!, radius!, tilt!, sp%, sampling%)
            SwMove% = status%
            EXIT FUNCTION
        END IF
    END IF

    IF sampling% AND Sweep.Segments < SWMAXSEGMENTS THEN
        Sweep.Segments = Sweep.Segments + 1
        segNo% = Sweep.Segments
        SegFirst(segNo%) = Sweep.Count + 1
        SegChars(segNo%) = LEN(RobStepText$(speed%, moveSteps)) + 2
        SegFromAz(segNo%) = Sweep.Az
        SegFromEl(segNo%) = Sweep.El
        SegToAz(segNo%) = az!
        SegToEl(segNo%) = el!
        SegFromTilt(segNo%) = Sweep.Tilt
        SegToTilt(segNo%) = tilt!
    END IF
    started! = TIMER
    status% = RobStartMoveTo%(speed%, target)
    IF status% <> ROBOK THEN
        SwMessageText = RobMessage$
        SwMove% = status%
        EXIT FUNCTION
    END IF
    readStatus% = ROBOK
    DO
        IF segNo% > 0 AND readStatus% = ROBOK THEN
            readStatus% = SwBlock%(value!)
            IF readStatus% = ROBOK AND Sweep.Count < SWMAXREADINGS THEN
                Sweep.Count = Sweep.Count + 1
                SwReading(Sweep.Count) = value!
                blocks% = blocks% + 1
                ' The peak is the reading that rose most above the lowest one
                ' before it, not simply the highest: a sweep that starts
                ' while the cell still glows from an earlier pass over the
                ' light begins high and falls, and that must not count.
                IF value! < Sweep.Lowest THEN Sweep.Lowest = value!
                IF value! - Sweep.Lowest > Sweep.Top - Sweep.FloorBefore THEN
                    Sweep.Top = value!
                    Sweep.TopAt = Sweep.Count
                    Sweep.FloorBefore = Sweep.Lowest
                END IF
                Sweep.Latest = value!
            END IF
        END IF
        status% = RobPollAck%
    LOOP WHILE status% = ROBMOVING
    seconds! = ElapsedSince!(started!)
    IF status% <> ROBOK THEN
        SwMessageText = RobMessage$
        SwMove% = status%
        EXIT FUNCTION
    END IF
    Sweep.Az = az!
    Sweep.El = el!
    Sweep.Radius = radius!
    Sweep.Tilt = tilt!
    IF readStatus% <> ROBOK THEN
        SwMove% = readStatus%
        EXIT FUNCTION
    END IF
    IF segNo% > 0 THEN
        SegCount(segNo%) = blocks%
        ' TIMER counts in ticks of 1/18.2 s: the block time is kept as the
        ' ratio of all sampled seconds to all blocks, which grows exact.
        Sweep.TotalBlocks = Sweep.TotalBlocks + blocks%
        Sweep.TotalSec = Sweep.TotalSec + seconds!
        IF Sweep.TotalSec > 1 THEN Sweep.BlockSec = Sweep.TotalSec / Sweep.TotalBlocks
        IF Sweep.Top - Sweep.Dark > Sweep.Best THEN Sweep.Best = Sweep.Top - Sweep.Dark
        IF blocks% > 0 THEN
            MapMark (SegFromAz(segNo%) + az!) / 2, (SegFromEl(segNo%) + el!) / 2, SkClamp!((Sweep.Latest - Sweep.Dark) / (SWFULLSCALE - Sweep.Dark), 0, 1)
        END IF
    END IF
    SwMove% = ROBOK
END FUNCTION

' True when the current sweep has passed its peak (SkPeakPassed%, on the
' largest rise above an earlier reading, as SwMove% follows it), also with
' the steps of room light taken out of its readings: a lamp switched on
' as the hand tilts down towards the darker table is a rise and a fall
' that is no peak at all.  Only a step within the rise can matter, so the
' readings are cleaned (a copy, by SkRemoveSteps) only if one is there.
' A lamp switched on after the peak is the opposite case: every reading
' after its step stands above the peak, so the light as read never falls
' back.  Its step lies just before the sweep's new top; once found, the
' light under it (StepJump, CleanTop, CleanFloor) is judged instead, at
' this and every later segment, without copying the readings again (a
' copy and a cleaning of 1000 readings cost the emulated PC about 0.25 s
' while the arm stands still).  A row in a bright room has also passed its
' peak once the second look along it says so (SwTrendPassed%).
FUNCTION SwPassedClean% ()
    DIM k%, jump!, stepped%, steps%, top!, floorBefore!, least%, passed%, minRise!
    SwPassedClean% = 0
    IF Sweep.FallStop THEN
        IF SwFellFromStart% THEN
            SwPassedClean% = -1
            EXIT FUNCTION
        END IF
    END IF
    IF Sweep.StepJump > 0 THEN
        SwPassedClean% = SwPassedUnder%
        EXIT FUNCTION
    END IF
    IF Sweep.BrightRow THEN
        IF SwTrendPassed% THEN
            SwPassedClean% = -1
            EXIT FUNCTION
        END IF
    END IF
    ' A row in a room that is not bright, whose light is steady, has also
    ' passed a faint rise (Sweep.FaintRow): a point far above or below it.
    minRise! = Setting.MinSignal
    IF Sweep.FaintRow THEN minRise! = Setting.MinSignal / SWFAINTSHARE
    passed% = SkPeakPassed%(Sweep.Top, Sweep.FloorBefore, Sweep.Latest, minRise!, SwFallShare!(Sweep.Top - Sweep.FloorBefore))
    IF passed% THEN
        ' Back from the top to the lowest reading before it.
        least% = 1
    ELSE
        ' Back from a top in the newest segment, if it stands MINSIGNAL
        ' above the reading SWSTEPBACK before it (else no step is there).
        IF Sweep.Segments = 0 THEN EXIT FUNCTION
        IF Sweep.TopAt < SegFirst(Sweep.Segments) THEN EXIT FUNCTION
        least% = Sweep.TopAt - SWSTEPBACK
        IF least% < 1 THEN least% = 1
        IF Sweep.Top - SwReading(least%) <= Setting.MinSignal THEN EXIT FUNCTION
    END IF
    k% = Sweep.TopAt
    DO WHILE k% > 3 * SKSTEPSPAN AND k% >= least% AND NOT stepped%
        IF SwReading(k%) <= Sweep.FloorBefore THEN EXIT DO
        jump! = SwReading(k%) - SwReading(k% - SKSTEPSPAN)
        IF jump! > Setting.MinSignal AND k% + 3 * SKSTEPSPAN <= Sweep.Count THEN
            IF SkIsStep%(SwReading(), k%, jump!, Setting.MinSignal) THEN stepped% = -1
        END IF
        k% = k% - 1
    LOOP
    IF NOT stepped% THEN
        SwPassedClean% = passed%
        EXIT FUNCTION
    END IF
    IF NOT passed% THEN
        ' The step, where it rises most (as SkRemoveSteps takes it): the
        ' light's largest rise before it, and its height.
        k% = SwStepNear%(k% + 1)
        SkLargestRise SwReading(), 1, k% - SKSTEPSPAN, top!, floorBefore!
        Sweep.CleanTop = top!
        Sweep.CleanFloor = floorBefore!
        Sweep.StepJump = SwReading(k% + 2 * SKSTEPSPAN) - SwReading(k% - SKSTEPSPAN)
        SwPassedClean% = SwPassedUnder%
        EXIT FUNCTION
    END IF
    DIM clean!(1 TO Sweep.Count)
    FOR k% = 1 TO Sweep.Count
        clean!(k%) = SwReading(k%)
    NEXT k%
    SkRemoveSteps clean!(), 1, Sweep.Count, Setting.MinSignal, steps%
    SkLargestRise clean!(), 1, Sweep.Count, top!, floorBefore!
    SwPassedClean% = SkPeakPassed%(top!, floorBefore!, clean!(Sweep.Count), Setting.MinSignal, SwFallShare!(top! - floorBefore!))
END FUNCTION

' SwPassedClean% after a lamp's step that came after the peak: the light
' under the step (every reading since, StepJump lower) has passed its top.
FUNCTION SwPassedUnder% ()
    IF Sweep.Top - Sweep.StepJump > Sweep.CleanTop THEN Sweep.CleanTop = Sweep.Top - Sweep.StepJump
    SwPassedUnder% = SkPeakPassed%(Sweep.CleanTop, Sweep.CleanFloor, Sweep.Latest - Sweep.StepJump, Setting.MinSignal, SwFallShare!(Sweep.CleanTop - Sweep.CleanFloor))
END FUNCTION

' A first-light sweep's peak: its steps of room light taken out of its
' readings (a lamp switched on during it lifts every later reading, and
' the step's top would otherwise stand out as much as the LEDs), then
' its most prominent reading (SwPeak).
SUB SwCleanPeak (az!, el!)
    DIM steps%
    SkRemoveSteps SwReading(), 1, Sweep.Count, Setting.MinSignal, steps%
    SwPeak az!, el!, -1
END SUB

' The current sweep's peak: the most prominent reading (SkProminentPeak%),
' located by SwLocate.  With strict% false, when nothing stands out even
' by a faint rise (MINSIGNAL / SWFAINTSHARE, as SwRiseNear! scales it),
' it is the reading that rose most instead (a climb sweep whose peak lies
' beyond its end rises to the end, and must be moved that way), or, when
' no reading stands that faint rise above the first, the first: the
' sweep began at or past the peak and falls from its start (the arm
' starts slowly, so its top may be a few readings in), and must be moved
' back, not towards a blip of noise further on.  Top, TopAt and
' FloorBefore are set to the one taken.
SUB SwPeak (az!, el!, strict%)
    DIM k%, prominence!, highest!, faint!
    IF Sweep.Count = 0 THEN EXIT SUB
    k% = SkProminentPeak%(SwReading(), 1, Sweep.Count, prominence!)
    faint! = SwRiseNear!(SwReading(k%), Setting.MinSignal / SWFAINTSHARE)
    IF strict% OR prominence! >= faint! THEN
        Sweep.TopAt = k%
        Sweep.Top = SwReading(k%)
        Sweep.FloorBefore = Sweep.Top - prominence!
    ELSE
        highest! = SwReading(1)
        FOR k% = 2 TO Sweep.Count
            IF SwReading(k%) > highest! THEN highest! = SwReading(k%)
        NEXT k%
        IF highest! - SwReading(1) < faint! THEN
            Sweep.TopAt = 1
            Sweep.Top = SwReading(1)
            Sweep.FloorBefore = Sweep.Top
        END IF
    END IF
    SwLocate az!, el!
END SUB

' Where the current sweep peaked: the pose of reading Sweep.TopAt's peak
' (smoothed, interpolated), corrected for the time the command took to
' reach the robot and for the cell's lag; PeakTilt is set to the hand's
' tilt there.
SUB SwLocate (az!, el!)
    DIM first%, last%, at!, k%, segNo%, n%, f!, lead!, tail!
    IF Sweep.TopAt = 0 THEN EXIT SUB
    first% = Sweep.TopAt - SWPEAKWINDOW
    last% = Sweep.TopAt + SWPEAKWINDOW
    IF first% < 1 THEN first% = 1
    IF last% > Sweep.Count THEN last% = Sweep.Count
    at! = SkPeakIndex!(SwReading(), first%, last%, SWSMOOTH)
    k% = INT(at! + .5)
    segNo% = 1
    DO WHILE segNo% < Sweep.Segments
        IF k% < SegFirst(segNo% + 1) THEN EXIT DO
        segNo% = segNo% + 1
    LOOP
    n% = SegCount(segNo%)
    lead! = SegChars(segNo%) * SWBITSPERCHAR / SWBAUD + SWPARSESEC + Setting.CellLag
    tail! = SWACKCHARS * SWBITSPERCHAR / SWBAUD - Setting.CellLag
    ' A fractional reading index: the fraction of its whole-numbered
    ' neighbour plus the fractional part, over the same segment.
    f! = SkReadingFraction!(k% - SegFirst(segNo%) + 1, n%, Sweep.BlockSec, lead!, tail!)
    f! = f! + (at! - k%) * Sweep.BlockSec / (n% * Sweep.BlockSec - lead! - tail!)
    f! = SkClamp!(f!, 0, 1)
    az! = SegFromAz(segNo%) + f! * (SegToAz(segNo%) - SegFromAz(segNo%))
    el! = SegFromEl(segNo%) + f! * (SegToEl(segNo%) - SegFromEl(segNo%))
    Sweep.PeakTilt = SegFromTilt(segNo%) + f! * (SegToTilt(segNo%) - SegFromTilt(segNo%))
END SUB

' A rise of counts! (the size it has at half the cell's supply) scaled to
' what it is near reading!: smaller when the cell is near the top of its
' curve (SkCellSlope!), as it is near the point in a bright room with
' bright LEDs, but never below SWLEASTRISE.
FUNCTION SwRiseNear! (reading!, counts!)
    DIM rise!
    rise! = counts! * SkCellSlope!(AdcVolts!(reading!, Adc.GainCode) / SWCELLVOLTS)
    IF rise! < SWLEASTRISE THEN rise! = SWLEASTRISE
    IF rise! > counts! THEN rise! = counts!
    SwRiseNear! = rise!
END FUNCTION

' A first-light row's azimuth sweep from where the hand is to toAz! at
' rowEl!, stopping once past a peak; with fell%, also once its light has
' only fallen by MINSIGNAL from its start (Sweep.FallStop).
FUNCTION SwRowSweep% (toAz!, rowEl!, fell%)
    SwBegin
    Sweep.FallStop = fell%
    Sweep.BrightRow = Sweep.Dark >= SWLOOKDARK
    Sweep.FaintRow = Sweep.Dark < SWLOOKDARK
    SwRowSweep% = SwSweepTo%(toAz!, rowEl!, Setting.ScanRadius, 0, ROBAUTOSPEED, SWROWSEGDEG, -1)
    Sweep.FallStop = 0
    Sweep.BrightRow = 0
    Sweep.FaintRow = 0
END FUNCTION

' True, once, when the move from home stood for row 1 (it passed a peak,
' so the row was not swept) and what it saw came to nothing: the rising
' hand can put that peak far from the point's azimuth, and half of the
' row's azimuths were never passed.  Row 1 is then swept before row 2.
FUNCTION SwRowAgain% ()
    SwRowAgain% = Sweep.MoveStood
    Sweep.MoveStood = 0
END FUNCTION

' A row's peak, into az!, el!: its most prominent reading, or in a bright
' room the second look's, or in a room that is not bright the light
' rising to an end of it (its start only when fromStart%: see
' SwEndPeak%).  True when the row saw the light at all.  margin! is
' raised to SWHIGHMARGIN when the point lies far above or below the row.
FUNCTION SwRowPeak% (fromStart%, az!, el!, margin!)
    DIM rise!, seen%, drift%, edge%
    ' A point far above or below the row shows only as a faint rise; the
    ' elevation sweep through it (which must then see MINSIGNAL /
    ' SWELEVSHARE) is cheaper than another row.
    SwCleanPeak az!, el!
    rise! = Sweep.Top - Sweep.FloorBefore
    seen% = rise! >= Setting.MinSignal / SWFAINTSHARE
    ' In a bright room a rise below SWDRIFTRISE * MINSIGNAL may be the
    ' room light's drift, so the second look alone decides, unless the rise
    ' lies too near an end of the row for the second look to see it there;
    ' elsewhere the second look is asked only when nothing stood out.
    drift% = Sweep.Dark >= SWLOOKDARK AND rise! < SWDRIFTRISE * Setting.MinSignal
    edge% = SwTrendHalfWidth% + SWTRENDSMOOTH
    IF seen% AND (Sweep.TopAt <= edge% OR Sweep.TopAt > Sweep.Count - edge%) THEN drift% = 0
    IF drift% THEN
        seen% = SwTrendPeak%(az!, el!, Setting.MinSignal / SWDRIFTFAINT)
        ' A rise not kept may still be the point's: the last look asks.
        IF NOT seen% THEN SwDoubt rise!, az!, el!
    ELSEIF NOT seen% THEN
        ' Not a bright room (that took the branch above).  Light rising to
        ' an end of the row curves up there, and the second look would see
        ' a bump on that curve, so the end is asked first.
        seen% = SwEndPeak%(az!, el!, Setting.MinSignal / SWFAINTSHARE, fromStart%)
        IF seen% THEN
            margin! = SWHIGHMARGIN
        ELSE
            seen% = SwTrendPeak%(az!, el!, Setting.MinSignal / SWFAINTSHARE)
        END IF
    END IF
    SwRowPeak% = seen%
END FUNCTION

' The segment of the current sweep that reading k% belongs to.
FUNCTION SwSegmentOf% (k%)
    DIM segNo%
    segNo% = 1
    DO WHILE segNo% < Sweep.Segments
        IF k% < SegFirst(segNo% + 1) THEN EXIT DO
        segNo% = segNo% + 1
    LOOP
    SwSegmentOf% = segNo%
END FUNCTION

' The readings of the current row that span SWTRENDDEG of azimuth.
FUNCTION SwTrendHalfWidth% ()
    DIM perDegree!
    SwTrendHalfWidth% = 0
    IF Sweep.Segments = 0 THEN EXIT FUNCTION
    perDegree! = Sweep.Count / (ABS(SegToAz(Sweep.Segments) - SegFromAz(1)) + .001)
    SwTrendHalfWidth% = INT(SWTRENDDEG * perDegree!)
END FUNCTION

' A second look at a row: in a bright room whose light drifts, a point
' far above or below the row is a broad bump of a few counts on a slope
' or on the drift's hump.  Finds the bump standing highest above the
' straight line through the readings SWTRENDDEG either side of it
' (SkDetrendedPeak%); if it stands at least least! counts above that line
' it becomes the row's peak, located the way SwPeak does, and the
' function is true.
FUNCTION SwTrendPeak% (az!, el!, least!)
    DIM k%, height!
    SwTrendPeak% = 0
    IF Sweep.Count = 0 OR Sweep.Segments = 0 THEN EXIT FUNCTION
    k% = SkDetrendedPeak%(SwReading(), 1, Sweep.Count, SwTrendHalfWidth%, SWTRENDSMOOTH, Setting.MinSignal / 2, height!)
    IF height! < least! THEN EXIT FUNCTION
    SwTakePeak k%, height!, az!, el!
    SwTrendPeak% = -1
END FUNCTION

' True when the second look, worked out on the row's newest readings as it
' goes (only in a bright room, Sweep.BrightRow), has seen a bump of
' MINSIGNAL / SWTRENDSTOP, and the row has passed its window's end by half
' of SWTRENDDEG more.  In a bright room a faint LED bump never rises the
' MINSIGNAL an early stop needs (SkPeakPassed%), so the row ran on to 88
' and the hand came back (up to 7 s for a point at azimuth -60).  The
' bump's height at reading k% is SkDetrendedPeak%'s (SkTrendHeight!: the
' smoothed reading above the straight line through the smoothed readings
' SwTrendHalfWidth% either side), for every SWTRENDSTRIDE-th k% once
' the readings to its window's end (and SKSTEPSPAN beyond) are in.
' A window is passed over if a step of room light (a change of more than
' MINSIGNAL / 2 over SKSTEPSPAN readings) lies at or after its start; only
' the latest step is kept (StepSeen), so that costs a few statements a
' reading, and the whole look a few ms a segment.  The row's peak is then
' chosen as before (SwRowPeak%), over the readings so far.
FUNCTION SwTrendPassed% ()
    DIM hw%, k%, height!, firstK%
    SwTrendPassed% = 0
    hw% = SwTrendHalfWidth%
    IF hw% <= SKSTEPSPAN THEN EXIT FUNCTION
    ' Steps of room light in the newest readings: the latest is kept.
    firstK% = Sweep.StepScanned + 1
    IF firstK% <= SKSTEPSPAN THEN firstK% = SKSTEPSPAN + 1
    FOR k% = firstK% TO Sweep.Count
        IF ABS(SwReading(k%) - SwReading(k% - SKSTEPSPAN)) > Setting.MinSignal / 2 THEN Sweep.StepSeen = k%
    NEXT k%
    Sweep.StepScanned = Sweep.Count
    IF Sweep.TrendNext = 0 THEN Sweep.TrendNext = hw% + SWTRENDSMOOTH + 1
    k% = Sweep.TrendNext
    DO WHILE k% + hw% + SWTRENDSMOOTH + SKSTEPSPAN <= Sweep.Count
        IF Sweep.StepSeen < k% - hw% - SWTRENDSMOOTH - 1 THEN
            height! = SkTrendHeight!(SwReading(), k%, hw%, SWTRENDSMOOTH)
            IF height! > Sweep.TrendBest THEN
                Sweep.TrendBest = height!
                Sweep.TrendAt = k%
            END IF
        END IF
        k% = k% + SWTRENDSTRIDE
    LOOP
    Sweep.TrendNext = k%
    IF Sweep.TrendBest >= Setting.MinSignal / SWTRENDSTOP AND k% - Sweep.TrendAt >= hw% / 2 THEN SwTrendPassed% = -1
END FUNCTION

' The status block for phase$.
SUB SwShow (phase$)
    MapStatus phase$, ElapsedSince!(Sweep.Started), Sweep.Best, Sweep.Az, Sweep.El, Sweep.Radius
END SUB

' A sampled sweep from where the hand is to (az!, el!, radius!) with the
' hand tilted by tilt!, in segments of at most segmentDeg! degrees (0:
' one segment).  With stopEarly% it ends once the light has peaked and
' fallen back.
FUNCTION SwSweepTo% (az!, el!, radius!, tilt!, sp%, segmentDeg!, stopEarly%)
    DIM parts%, k%, status%, fromAz!, fromEl!, fromTilt!, f!, span!
    fromAz! = Sweep.Az
    fromEl! = Sweep.El
    fromTilt! = Sweep.Tilt
    span! = ABS(az! - fromAz!)
    IF ABS(el! - fromEl!) > span! THEN span! = ABS(el! - fromEl!)
    IF ABS(tilt! - fromTilt!) > span! THEN span! = ABS(tilt! - fromTilt!)
    parts% = 1
    IF segmentDeg! > 0 THEN parts% = INT(span! / segmentDeg! + .999)
    IF parts% < 1 THEN parts% = 1
    IF parts% > SWMAXSEGMENTS THEN parts% = SWMAXSEGMENTS
    FOR k% = 1 TO parts%
        f! = k% / parts%
        status% = SwMove%(fromAz! + f! * (az! - fromAz!), fromEl! + f! * (el! - fromEl!), radius!, fromTilt! + f! * (tilt! - fromTilt!), sp%, -1)
        IF status% <> ROBOK THEN
            SwSweepTo% = status%
            EXIT FUNCTION
        END IF
        SwShow "sweeping"
        IF stopEarly% THEN
            IF SwPassedClean% THEN EXIT FOR
        END IF
    NEXT k%
    SwSweepTo% = ROBOK
END FUNCTION

' Takes reading k%, standing rise! above the readings around it, for the
' current sweep's peak (Top, TopAt, FloorBefore) and locates it (SwLocate).
SUB SwTakePeak (k%, rise!, az!, el!)
    Sweep.TopAt = k%
    Sweep.Top = SwReading(k%)
    Sweep.FloorBefore = Sweep.Top - rise!
    SwLocate az!, el!
END SUB

' The registers of shell pose (az!, el!, radius!), the hand pointing along
' the radius.  SWUNREACHABLE (with KINEMAT's reason) if the arm cannot.
FUNCTION SwTargetFor% (az!, el!, radius!, target AS StepRecord)
    DIM pose AS PoseRecord, x!, y!, z!, code%
    KinShellToCartesian az!, el!, radius!, x!, y!, z!
    KinSetPose pose, x!, y!, z!, el!, 0, 0
    code% = KinBackward%(pose, KINROLLARM, target)
    IF code% <> KINOK THEN
        SwMessageText = "Cannot reach azimuth" + STR$(INT(az! + .5)) + ", elevation" + STR$(INT(el! + .5)) + ", radius" + STR$(radius!) + ": " + KinDetail$
        SwTargetFor% = SWUNREACHABLE
        EXIT FUNCTION
    END IF
    SwTargetFor% = ROBOK
END FUNCTION

' Tilts the hand of registers target by tilt! degrees (up when positive)
' with the wrist alone: the hand stays where it is and looks elsewhere.
' SWUNREACHABLE when the wrist cannot bend so far there.
FUNCTION SwTilted% (tilt!, target AS StepRecord)
    DIM pose AS PoseRecord, check AS StepRecord, turn&
    turn& = KinRound&(KINSTEPSWRIST * tilt! / KINDEGPERRAD)
    target.J4 = target.J4 + turn&
    target.J5 = target.J5 + turn&
    KinForward target, KINROLLARM, pose
    IF KinBackward%(pose, KINROLLARM, check) <> KINOK THEN
        SwMessageText = "Cannot tilt the hand" + STR$(INT(tilt! + .5)) + " degrees: " + KinDetail$
        SwTilted% = SWUNREACHABLE
        EXIT FUNCTION
    END IF
    SwTilted% = ROBOK
END FUNCTION

' The tilt nearest tilt! (trying SWLOOKSTEP degrees nearer 0 each time)
' that the wrist can give the hand at (az!, el!) on the SCANRADIUS shell;
' 0 when it can tilt no way towards tilt!.  The tilts it refuses are not
' news: SwMessage$ is left as it was.
FUNCTION SwTiltLimit! (az!, el!, tilt!)
    DIM target AS StepRecord, status%, t!, before$
    before$ = SwMessageText
    t! = tilt!
    DO WHILE ABS(t!) >= SWLOOKSTEP
        status% = SwTargetFor%(az!, el!, Setting.ScanRadius, target)
        IF status% = ROBOK THEN status% = SwTilted%(t!, target)
        IF status% = ROBOK THEN EXIT DO
        t! = t! - SWLOOKSTEP * SGN(t!)
    LOOP
    IF ABS(t!) < SWLOOKSTEP THEN t! = 0
    SwMessageText = before$
    SwTiltLimit! = t!
END FUNCTION
'==== LIB/MAIN.BAS: SUBs and FUNCTIONs ====

' Shows prompt$ and waits for a key.  With allowed$ <> "" only those keys
' (either case) are taken; the key is returned in upper case.
FUNCTION AskKey$ (prompt$, allowed$)
    DIM k$
    PRINT
    PRINT prompt$
    DO
        DO
            k$ = INKEY$
        LOOP WHILE k$ = ""
        k$ = UCASE$(k$)
    LOOP UNTIL allowed$ = "" OR INSTR(allowed$, k$) > 0
    AskKey$ = k$
END FUNCTION

' Home pose and registers: either the operator says the arm is already
' calibrated (the registers read at start are trusted), or the arm goes
' into TRAIN mode for the operator to jog it to the home pose with the
' pendant, and @RESET makes that pose zero.  Each joint is to arrive at
' home moving in its positive direction (Table A-1), so that its gear
' slack is taken up the way every later sweep and approach moves
' (SWEEP.BAS): backlash then costs nothing in the coordinates shown.
FUNCTION Calibrate% ()
    DIM k$, status%
    PRINT
    PRINT "Home pose: X = 5 in, Y = 0, Z = 0 (fingertips on the table), pitch -90,"
    PRINT "roll 0, hand closed: the pose the registers count from."
    k$ = AskKey$("Y = the arm is calibrated at home, C = calibrate now with the teach pendant", "YC")
    IF k$ = "Y" THEN
        Calibrate% = ROBOK
        EXIT FUNCTION
    END IF
    PRINT "TRAIN mode: jog the arm to the home pose with the pendant, finishing each"
    PRINT "joint with a key of the top row (1-5: base counterclockwise, shoulder, elbow"
    PRINT "and pitch down), then press MODE."
    status% = RobTrain%(Setting.TrainSpeed, TRAINSECONDS)
    IF status% = ROBOK THEN status% = RobReset%
    IF status% = ROBOK THEN PRINT "Calibrated: the registers are zero at the home pose."
    Calibrate% = status%
END FUNCTION

' Closes everything, shows text$ and ends the program.
SUB Finish (text$)
    PRINT text$
    AdcClose
    RobClose
    SYSTEM
END SUB

' The converter's gain code (0-3) for gain 1, 2, 4 or 8.
FUNCTION GainCodeFor% (gain%)
    SELECT CASE gain%
        CASE 2
            GainCodeFor% = 1
        CASE 4
            GainCodeFor% = 2
        CASE 8
            GainCodeFor% = 3
        CASE ELSE
            GainCodeFor% = 0
    END SELECT
END FUNCTION

' Parks the arm: in to the first-light shell (never sweeping the hand
' low across the table), then to the home registers.
FUNCTION GoHome% ()
    DIM home AS StepRecord, status%
    status% = SwGoTo%(Sweep.Az, Setting.ScanElev, Setting.ScanRadius)
    IF status% = ROBOK THEN status% = RobMoveTo%(ROBAUTOSPEED, home)
    IF status% = ROBOK THEN
        Sweep.Az = 0
        Sweep.El = 0
        Sweep.Radius = 0
    END IF
    GoHome% = status%
END FUNCTION

' One search, timed from started! (TIMER when the start key was read).
FUNCTION RunSearch% (started!)
    DIM status%, found%, confirmed%, row%, az!, el!, elapsed!, lowest!, counts!
    DIM target AS StepRecord, pose AS PoseRecord
    CLS
    ShowTitle
    lowest! = SkLowestElevation!(Setting.Reach, Setting.MinHeight, KINSHOULDERHEIGHT)
    MapDraw -Setting.AzLimit, Setting.AzLimit, lowest!, Setting.ElMax
    SwInit started!, Sensor.PerBlock, Sensor.BlockSec, Sensor.Dark
    status% = SwLight%(Setting.Leds)
    IF status% <> ROBOK THEN
        RunSearch% = status%
        EXIT FUNCTION
    END IF
    ' First light row by row, until the climb confirms what a row saw;
    ' after the last row, a look with the LEDs switched off and on, whose
    ' light is known to be the LEDs', so that the climb asks less of it.
    ' Row 1 comes twice when the move from home stood for it in vain.
    row% = 0
    DO
        row% = row% + 1
        counts! = Setting.MinSignal
        IF row% <= SWROWS THEN
            status% = SwFirstLight%(row%, found%, az!, el!)
        ELSE
            status% = SwLedLook%(found%, az!, el!)
            counts! = Setting.MinSignal / SWELEVSHARE
        END IF
        IF status% = ROBOK AND found% THEN
            status% = SwClimb%(az!, el!, counts!, confirmed%)
            found% = confirmed%
        END IF
        IF status% <> ROBOK THEN
            RunSearch% = status%
            EXIT FUNCTION
        END IF
        IF NOT found% THEN
            IF SwRowAgain% THEN row% = row% - 1
        END IF
    LOOP UNTIL found% OR row% > SWROWS
    IF NOT found% THEN
        MapNote "No signal anywhere on the shell: are the LEDs connected and facing the arm?"
        ' Parked in front of the robot, well clear of the table (the home
        ' pose has the fingertips on it, where a slipped cable would press
        ' them into it).
        status% = SwGoTo%(0, Setting.ScanElev, Setting.ScanRadius)
        LOCATE PROMPTROW - 1, 1
        IF status% = ROBOK THEN PRINT "Search complete, no light found. The arm is parked in front of the robot." ELSE PRINT "Parking failed: "; SwMessage$
        RunSearch% = status%
        EXIT FUNCTION
    END IF

    ' The point's coordinates as the robot will be commanded to them: the
    ' backward solution's registers put back through the forward solution.
    status% = SwTargetFor%(az!, el!, Setting.Reach, target)
    IF status% <> ROBOK THEN
        RunSearch% = status%
        EXIT FUNCTION
    END IF
    KinForward target, KINROLLARM, pose
    MapNote SwMessage$
    LOCATE PROMPTROW - 1, 1
    PRINT USING "TARGET FOUND at azimuth ###.# deg, elevation ###.# deg"; az!; el!
    PRINT USING "X = ###.## in   Y = ###.## in   Z = ###.## in"; pose.X; pose.Y; pose.Z
    status% = SwApproach%(az!, el!)
    elapsed! = ElapsedSince!(started!)
    IF status% <> ROBOK THEN
        PRINT "The move to the point failed: "; SwMessage$
        RunSearch% = status%
        EXIT FUNCTION
    END IF
    SwShow "at the point"
    LOCATE PROMPTROW + 1, 1
    PRINT USING "Search time, start key to arrival: ###.## s"; elapsed!
    RunSearch% = ROBOK
END FUNCTION

' Dark and lit readings at the chosen gain, and how many conversions make
' one reading of a flicker period.  The hand is at home, looking at the
' table, so the lit reading shows little more than the room.
FUNCTION SelfTest% ()
    DIM status%, dark!, lit!, average!, count&, t0!, t1!
    PRINT
    PRINT "Sensor self-test:";
    status% = AdcSetInput%(0, GainCodeFor%(Setting.Gain))
    IF status% = ADCOK THEN status% = AdcSetLeds%(LEDNONE)
    IF status% = ADCOK THEN
        AdcWait DARKSETTLESEC
        status% = AdcReadAverage%(TESTREADS, dark!)
    END IF
    IF status% = ADCOK THEN status% = AdcSetLeds%(Setting.Leds)
    IF status% = ADCOK THEN
        AdcWait LITSETTLESEC
        status% = AdcReadAverage%(TESTREADS, lit!)
    END IF
    IF status% <> ADCOK THEN
        SelfTest% = status%
        EXIT FUNCTION
    END IF
    PRINT " gain"; Setting.Gain; "- LEDs off"; INT(dark!); "counts, on"; INT(lit!); "counts"

    ' Conversions per second: counted from one TIMER tick to the first
    ' tick RATESECONDS later, so the count is not cut by a partial tick.
    ' They are taken in averages of TESTREADS by AdcReadAverage%, the loop
    ' the sweeps read with (SWEEP.BAS, SwBlock%): a loop that also asked
    ' TIMER after every conversion ran a fifth slower on the bench, and
    ' a reading of the conversions it counted for one flicker period then
    ' lasted only four fifths of one.
    t0! = TIMER
    DO
        t1! = TIMER
    LOOP WHILE t1! = t0!
    DO
        status% = AdcReadAverage%(TESTREADS, average!)
        count& = count& + TESTREADS
    LOOP WHILE ElapsedSince!(t1!) < RATESECONDS AND (status% = ADCOK OR status% = ADCOVERLOAD)
    Sensor.PerBlock = INT(count& / ElapsedSince!(t1!) / Setting.FlickerHz + .5)
    IF Sensor.PerBlock < 1 THEN Sensor.PerBlock = 1
    Sensor.BlockSec = Sensor.PerBlock * ElapsedSince!(t1!) / count&
    Sensor.Dark = dark!
    PRINT "Converter:"; INT(count& / ElapsedSince!(t1!)); "readings/s;"; Sensor.PerBlock; "averaged per flicker period"
    SelfTest% = ADCOK
END FUNCTION

' The title line.
SUB ShowTitle
    LOCATE 1, 1
    PRINT TITLE
END SUB
