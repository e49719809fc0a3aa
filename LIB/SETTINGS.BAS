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
