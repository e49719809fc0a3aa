' TSETTING.BAS - built by "python -m labrun.flatten build"
' from TESTS/SRC/TSETTING.BAS with LIB/SETTINGS.BAS, LIB/TESTKIT.BAS.
' Edit those files and build again, or edit this one and run
' "python -m labrun.flatten split": it puts every part back into its
' file by the ==== marker lines, so leave the markers as they are.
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
'==== TESTS/SRC/TSETTING.BAS: heading and DECLAREs ====
' TSETTING.BAS - unit tests of LIB/SETTINGS.BAS: reading SEARCH.CFG.
'
' Uses: SETTINGS, TESTKIT
'
' Needs no robot and no card.  Writes small settings files in its folder
' (the test runners give it a scratch one), reads each with CfgRead% over
' the defaults, and checks what was taken and what was refused, with the
' line number, against the rules written at the top of SETTINGS.BAS.

DECLARE FUNCTION ReadText% (text$)
DECLARE SUB TestComplaints ()
DECLARE SUB TestDefaults ()
DECLARE SUB TestValues ()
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
'==== LIB/TESTKIT.BAS: module-level code ====

DIM SHARED TestPassed AS INTEGER
DIM SHARED TestFailed AS INTEGER
'==== TESTS/SRC/TSETTING.BAS: module-level code ====

CONST CFGFILE = "TSETTING.CFG"

TestDefaults
TestValues
TestComplaints
KILL CFGFILE
TestSummary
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
'==== TESTS/SRC/TSETTING.BAS: SUBs and FUNCTIONs ====

' Writes text$ as the settings file, one line per "|"-separated part,
' then reads it over the defaults; CfgRead%'s status.
FUNCTION ReadText% (text$)
    DIM f%, rest$, bar%
    f% = FREEFILE
    OPEN CFGFILE FOR OUTPUT AS #f%
    rest$ = text$
    bar% = INSTR(rest$, "|")
    DO WHILE bar% > 0
        PRINT #f%, LEFT$(rest$, bar% - 1)
        rest$ = MID$(rest$, bar% + 1)
        bar% = INSTR(rest$, "|")
    LOOP
    PRINT #f%, rest$
    CLOSE #f%
    CfgDefaults
    f% = FREEFILE
    OPEN CFGFILE FOR INPUT AS #f%
    ReadText% = CfgRead%(f%)
    CLOSE #f%
END FUNCTION

' The built-in values, and a file that says nothing keeps them.
SUB TestDefaults
    CfgDefaults
    Check (Setting.ComPort = "COM2"), "default port COM2 (the handout's)"
    CheckNear CDBL(Setting.Reach), 17.5#, 0#, "default reach 17.5 in (the handout's)"
    Check (Setting.Leds = 240), "all four LEDs lit by default"
    Check (Setting.AzLeds = 128 + 32), "the last azimuth sweep lights LEDs 1 and 3 (above and below)"
    Check (Setting.ElLeds = 64 + 16), "the last elevation sweep lights LEDs 2 and 4 (beside)"
    Check (ReadText%("") = CFGOK), "an empty file is fine"
    CheckNear CDBL(Setting.LoadOz), 0#, 0#, "and keeps the defaults"
END SUB

' Notes, blank lines, any case and spaces around "=" are all fine.
SUB TestValues
    Check (ReadText%("' a note|# another note||comport = com1|LOADOZ = 8|  ScanRadius=10.5  |MINSIGNAL = .5E2") = CFGOK), "notes, blank lines, any case, spaces: " + CfgMessage$
    Check (Setting.ComPort = "COM1"), "COMPORT taken"
    CheckNear CDBL(Setting.LoadOz), 8#, 0#, "LOADOZ taken"
    CheckNear CDBL(Setting.ScanRadius), 10.5#, 0#, "SCANRADIUS taken"
    CheckNear CDBL(Setting.MinSignal), 50#, 0#, "a number in E notation"
    Check (ReadText%("AZLEDS = 240|ELLEDS = 48") = CFGOK), "both sweep patterns taken: " + CfgMessage$
    Check (Setting.AzLeds = 240 AND Setting.ElLeds = 48), "as given"
    Check (Setting.Leds = 240), "and LEDS is left alone"
    CheckNear CDBL(Setting.Reach), 17.5#, 0#, "a setting the file leaves out keeps its default"
END SUB

' Each refusal names the line; reading stops at the first one.
SUB TestComplaints
    Check (ReadText%("LOADOZ = 4|SPEED = 200") = CFGBAD), "an unknown setting is refused"
    Check (LEFT$(CfgMessage$, 45) = "SEARCH.CFG line 2: unknown setting SPEED (kno"), "and named with its line: " + CfgMessage$
    Check (ReadText%("REACH = 20") = CFGBAD), "a reach beyond the arm's 17.8 in is refused"
    Check (CfgMessage$ = "SEARCH.CFG line 1: REACH must lie between 12 and 17.8"), "with its range: " + CfgMessage$
    Check (ReadText%("|GAIN = 3") = CFGBAD), "a gain the card does not have is refused"
    Check (CfgMessage$ = "SEARCH.CFG line 2: GAIN must be 1, 2, 4 or 8"), "with the gains it has: " + CfgMessage$
    Check (ReadText%("LEDS = 100") = CFGBAD), "an LED pattern with low bits is refused"
    Check (ReadText%("AZLEDS = 0") = CFGBAD), "a sweep with no LED lit is refused"
    Check (LEFT$(CfgMessage$, 48) = "SEARCH.CFG line 1: AZLEDS is a port C pattern fr"), "under its own name: " + CfgMessage$
    Check (ReadText%("COMPORT = COM3") = CFGBAD), "only COM1 and COM2 are offered"
    Check (CfgMessage$ = "SEARCH.CFG line 1: COMPORT must be COM1 or COM2"), "and said so: " + CfgMessage$
    Check (ReadText%("LOADOZ = heavy") = CFGBAD), "a word where a number belongs is refused"
    Check (CfgMessage$ = "SEARCH.CFG line 1: LOADOZ needs a number, not HEAVY"), "and quoted: " + CfgMessage$
    Check (ReadText%("LOADOZ 8") = CFGBAD), "a line without = is refused"
    Check (CfgMessage$ = "SEARCH.CFG line 1: expected NAME = value, found LOADOZ 8"), "and shown: " + CfgMessage$
    Check (ReadText%("LOADOZ = 0") = CFGOK), "zero is a number"
END SUB
