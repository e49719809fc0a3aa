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
