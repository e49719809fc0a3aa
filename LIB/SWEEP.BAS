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
