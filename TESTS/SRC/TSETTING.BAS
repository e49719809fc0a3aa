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

CONST CFGFILE = "TSETTING.CFG"

TestDefaults
TestValues
TestComplaints
KILL CFGFILE
TestSummary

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
