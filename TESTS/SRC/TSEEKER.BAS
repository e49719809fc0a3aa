' TSEEKER.BAS - unit tests of LIB/SEEKER.BAS, the search's arithmetic.
'
' Uses: SEEKER, TESTKIT
'
' Needs no robot and no card.  Run by "python -m labrun basic-tests" under
' the emulator and, when qb64pe is on PATH, under QB64.  Prints one line
' per failed check, then "N passed, N failed" (see LIB/TESTKIT.BAS).
' Expected values are worked by hand from the definitions in SEEKER.BAS.

DECLARE SUB TestAngles ()
DECLARE SUB TestCellSlope ()
DECLARE SUB TestDetrendedPeak ()
DECLARE SUB TestEndPeak ()
DECLARE SUB TestLargestRise ()
DECLARE SUB TestPeakIndex ()
DECLARE SUB TestPeakPassed ()
DECLARE SUB TestProminentPeak ()
DECLARE SUB TestReadingFraction ()
DECLARE SUB TestRemoveSteps ()
DECLARE SUB TestSight ()
DECLARE SUB TestSmoothed ()
DECLARE SUB TestSplitShare ()

CONST SAMPLES = 40
CONST LONGSAMPLES = 120

TestAngles
TestCellSlope
TestSmoothed
TestPeakIndex
TestPeakPassed
TestLargestRise
TestProminentPeak
TestDetrendedPeak
TestEndPeak
TestRemoveSteps
TestReadingFraction
TestSight
TestSplitShare
TestSummary

' Light rising steeply to a row's end (SkEndPeak%), on 120 readings, with
' the top within 10 readings of an end, measured over the 20 readings
' beside it, needing a rise of 10.
SUB TestEndPeak
    DIM v!(1 TO LONGSAMPLES), k%, rise!
    ' Room light sloping up by 15 counts over the whole row (0.125 a
    ' reading): 20 readings before the top it was only 2.5 lower.
    FOR k% = 1 TO LONGSAMPLES
        v!(k%) = 2700 + .125 * k%
    NEXT k%
    k% = SkEndPeak%(v!(), 1, LONGSAMPLES, 10, 20, 10, -1, rise!)
    Check (k% = 0), "a gentle slope to the end is no peak: rise" + STR$(rise!)
    ' Flat to reading 90, then one count a reading up to 2730 at 120: the
    ' lowest of readings 100 to 119 is 2710, a rise of 20.
    FOR k% = 1 TO LONGSAMPLES
        v!(k%) = 2700
        IF k% > 90 THEN v!(k%) = 2700 + k% - 90
    NEXT k%
    k% = SkEndPeak%(v!(), 1, LONGSAMPLES, 10, 20, 10, 0, rise!)
    Check (k% = LONGSAMPLES AND rise! = 20), "a steep rise to the end: got" + STR$(k%) + STR$(rise!)
    ' The same reversed, falling from the start: only when the start counts.
    FOR k% = 1 TO LONGSAMPLES
        v!(k%) = 2700
        IF k% < 31 THEN v!(k%) = 2730 - k% + 1
    NEXT k%
    k% = SkEndPeak%(v!(), 1, LONGSAMPLES, 10, 20, 10, 0, rise!)
    Check (k% = 0), "a fall from the start, the start not counted"
    k% = SkEndPeak%(v!(), 1, LONGSAMPLES, 10, 20, 10, -1, rise!)
    Check (k% = 1 AND rise! = 20), "a fall from the start: got" + STR$(k%) + STR$(rise!)
    ' A top 5 readings before the end (2725 at 115, then down to 2720):
    ' the lowest of readings 95 to 114 is 2705.
    FOR k% = 1 TO LONGSAMPLES
        v!(k%) = 2700
        IF k% > 90 THEN v!(k%) = 2700 + k% - 90
        IF k% > 115 THEN v!(k%) = 2725 - (k% - 115)
    NEXT k%
    k% = SkEndPeak%(v!(), 1, LONGSAMPLES, 10, 20, 10, 0, rise!)
    Check (k% = 115 AND rise! = 20), "a top just before the end: got" + STR$(k%) + STR$(rise!)
    ' A bump in the middle (top 2730 at reading 60) is not at an end.
    FOR k% = 1 TO LONGSAMPLES
        v!(k%) = 2730 - ABS(k% - 60)
    NEXT k%
    k% = SkEndPeak%(v!(), 1, LONGSAMPLES, 10, 20, 10, -1, rise!)
    Check (k% = 0), "a bump in the middle is not an end's"
END SUB

' The largest rise above an earlier reading, as a sweep's early stop
' measures it.
SUB TestLargestRise
    DIM v!(1 TO 6), top!, floorBefore!
    ' 5 3 8 1 6 2: 3 -> 8 and 1 -> 6 both rise by 5; the first is kept.
    v!(1) = 5: v!(2) = 3: v!(3) = 8: v!(4) = 1: v!(5) = 6: v!(6) = 2
    SkLargestRise v!(), 1, 6, top!, floorBefore!
    Check (top! = 8 AND floorBefore! = 3), "the first of two equal rises: got" + STR$(top!) + STR$(floorBefore!)
    ' From reading 4 on (1 6 2) the rise is 1 -> 6.
    SkLargestRise v!(), 4, 6, top!, floorBefore!
    Check (top! = 6 AND floorBefore! = 1), "a rise within readings 4 to 6: got" + STR$(top!) + STR$(floorBefore!)
    ' 9 7 4 only falls: no rise, both at the first reading.
    v!(1) = 9: v!(2) = 7: v!(3) = 4
    SkLargestRise v!(), 1, 3, top!, floorBefore!
    Check (top! = 9 AND floorBefore! = 9), "a falling series has no rise: got" + STR$(top!) + STR$(floorBefore!)
END SUB

' The cell's slope against its slope at half the supply.
SUB TestCellSlope
    DIM r!, lowShift!, highShift!
    CheckNear CDBL(SkCellSlope!(.3)), 1#, 0#, "below half the supply, 1"
    CheckNear CDBL(SkCellSlope!(.5)), 1#, 0#, "at half the supply, 1"
    CheckNear CDBL(SkCellSlope!(.75)), .75#, .0001#, "at 3/4: 4 * .75 * .25"
    CheckNear CDBL(SkCellSlope!(.98)), .0784#, .0001#, "at .98: 4 * .98 * .02"
    CheckNear CDBL(SkCellSlope!(1.2)), 0#, .0001#, "beyond the supply, clamped to it"
    ' The divider itself: share = 1 / (1 + r), r = Rcell / Rload.  The cell's
    ' resistance 1 % higher moves the share at .9 (r = 1/9) by .36 of what
    ' it moves it at .5 (r = 1), within the 1 % step's curvature.
    r! = 1 / 9
    highShift! = 1 / (1 + r!) - 1 / (1 + 1.01 * r!)
    lowShift! = 1 / (1 + 1) - 1 / (1 + 1.01)
    CheckNear CDBL(highShift! / lowShift!), CDBL(SkCellSlope!(.9)), .005#, "a divider's move at .9 against .5"
END SUB

' The arcsine, clamping, and the lowest elevation of the search region.
SUB TestAngles
    CheckNear CDBL(SkArcSin!(.5)), 30#, .001#, "arcsine of 0.5"
    CheckNear CDBL(SkArcSin!(-1)), -90#, .001#, "arcsine of -1"
    CheckNear CDBL(SkArcSin!(0)), 0#, .001#, "arcsine of 0"
    CheckNear CDBL(SkArcSin!(1.5)), 90#, .001#, "arcsine beyond 1 is clamped"
    CheckNear CDBL(SkClamp!(5, 0, 3)), 3#, 0#, "clamp above"
    CheckNear CDBL(SkClamp!(-5, 0, 3)), 0#, 0#, "clamp below"
    CheckNear CDBL(SkClamp!(2, 0, 3)), 2#, 0#, "clamp inside"
    ' 1 in above the table with the shoulder 7.68 in up and a 17.5 in reach:
    ' sin(elevation) = (1 - 7.68) / 17.5 = -0.38171, elevation -22.44 deg.
    CheckNear CDBL(SkLowestElevation!(17.5, 1, 7.68)), -22.44#, .01#, "lowest elevation"
END SUB

' A parabola sampled at whole indices peaks between them; smoothing a
' parabola over three samples lowers it evenly and keeps its vertex.
SUB TestPeakIndex
    DIM v!(1 TO SAMPLES), k%
    FOR k% = 1 TO SAMPLES
        v!(k%) = 1000 - (k% - 20.3) * (k% - 20.3)
    NEXT k%
    CheckNear CDBL(SkPeakIndex!(v!(), 1, SAMPLES, 0)), 20.3#, .001#, "parabola vertex, no smoothing"
    CheckNear CDBL(SkPeakIndex!(v!(), 1, SAMPLES, 1)), 20.3#, .001#, "parabola vertex, smoothed"
    CheckNear CDBL(SkPeakIndex!(v!(), 10, 30, 1)), 20.3#, .001#, "parabola vertex within a window"

    ' A clipped converter gives a plateau: its middle is the peak.
    FOR k% = 1 TO SAMPLES
        v!(k%) = 100
    NEXT k%
    v!(12) = 200
    v!(13) = 300
    v!(14) = 300
    v!(15) = 300
    v!(16) = 300
    v!(17) = 200
    CheckNear CDBL(SkPeakIndex!(v!(), 1, SAMPLES, 0)), 14.5#, .001#, "middle of a plateau"

    ' Light still rising at the end of the sweep: the peak is the last reading.
    FOR k% = 1 TO SAMPLES
        v!(k%) = k%
    NEXT k%
    CheckNear CDBL(SkPeakIndex!(v!(), 1, SAMPLES, 0)), CDBL(SAMPLES), .001#, "rising to the end"
END SUB

' Passed once the latest reading fell back by the share of the rise.
SUB TestPeakPassed
    Check SkPeakPassed%(300, 100, 190, 50, .5), "fell by more than half of a rise of 200"
    Check NOT SkPeakPassed%(300, 100, 210, 50, .5), "fell by less than half"
    Check NOT SkPeakPassed%(130, 100, 100, 50, .5), "a rise of 30 is below the 50 asked"
    Check SkPeakPassed%(150, 100, 125, 50, .5), "exactly half of exactly the rise asked"
END SUB

' A bump of 50 on a background rising steadily by 10 per reading: the
' bump stands out by 50 - 10 = 40 (it falls to 10 below its top one
' reading later and the rise continues), the rising end by nothing.
SUB TestProminentPeak
    DIM v!(1 TO SAMPLES), k%, p!
    FOR k% = 1 TO SAMPLES
        v!(k%) = 10 * k%
    NEXT k%
    v!(12) = v!(12) + 50
    k% = SkProminentPeak%(v!(), 1, SAMPLES, p!)
    Check (k% = 12), "the bump, not the rising end: got" + STR$(k%)
    CheckNear CDBL(p!), 40#, .001#, "the bump's prominence"
    FOR k% = 1 TO SAMPLES
        v!(k%) = 10 * k%
    NEXT k%
    k% = SkProminentPeak%(v!(), 1, SAMPLES, p!)
    Check (k% = 1), "nothing stands out of a steady rise: got" + STR$(k%)
    CheckNear CDBL(p!), 0#, .001#, "no prominence in a steady rise"
    ' Two bumps of 50 on a level of 100, either side of a dip to 50: each
    ' stands out by 50, and the first is taken; lifted by 10, the second.
    FOR k% = 1 TO SAMPLES
        v!(k%) = 100
    NEXT k%
    v!(5) = 150
    v!(10) = 50
    v!(15) = 150
    k% = SkProminentPeak%(v!(), 1, SAMPLES, p!)
    Check (k% = 5), "of two bumps standing out equally, the first: got" + STR$(k%)
    v!(15) = 160
    k% = SkProminentPeak%(v!(), 1, SAMPLES, p!)
    Check (k% = 15), "the bump after the dip, now standing out more: got" + STR$(k%)
    CheckNear CDBL(p!), 60#, .001#, "its prominence, down to the level after it"
END SUB

' A lamp switched on is a step: taken out, every later reading is lowered
' by the change across SKSTEPSPAN (10) readings.  The LEDs' bump, even a
' narrow one, rises and falls again and is left as it was.
SUB TestRemoveSteps
    DIM v!(1 TO LONGSAMPLES), k%, steps%, p!
    ' Room light drifting down half a count a reading, a lamp adding 100
    ' from reading 60 on.  The change across 10 readings is first whole
    ' at reading 60; the step is measured from reading 50 to reading 80,
    ' 20 after it, so it includes 30 readings of the drift: 100 - 15 = 85,
    ' taken off readings 80 to 120 (the last: 1000 - 60 + 100 - 85 = 955);
    ' readings 51 to 79 take reading 50's value, 1000 - 25 = 975.
    FOR k% = 1 TO LONGSAMPLES
        v!(k%) = 1000 - .5 * k%
        IF k% >= 60 THEN v!(k%) = v!(k%) + 100
    NEXT k%
    SkRemoveSteps v!(), 1, LONGSAMPLES, 40, steps%
    Check (steps% = 1), "one step on a slope: got" + STR$(steps%)
    CheckNear CDBL(v!(LONGSAMPLES)), 955#, .001#, "the last reading lowered by the step"
    CheckNear CDBL(v!(55)), 975#, .001#, "a reading within the step set to the level before it"
    CheckNear CDBL(v!(75)), 975#, .001#, "and one in the 20 after it"
    CheckNear CDBL(v!(80)), 975#, .001#, "the first reading lowered joins the level before"
    CheckNear CDBL(v!(40)), 980#, .001#, "a reading before the step kept"

    ' A cell with a slow tail: of a lamp's 100 counts, 80 come at reading
    ' 60 and the other 20 evenly over the 24 readings after.  The largest
    ' change across 10 readings is at reading 69, 80 + 20 * 9 / 24; from
    ' reading 59 to reading 89 the step is the whole 100, so the readings
    ' after it are flat at 1000 again.
    FOR k% = 1 TO LONGSAMPLES
        v!(k%) = 1000
        IF k% >= 60 THEN v!(k%) = 1080 + 20 * (k% - 60) / 24
        IF k% >= 84 THEN v!(k%) = 1100
    NEXT k%
    SkRemoveSteps v!(), 1, LONGSAMPLES, 40, steps%
    Check (steps% = 1), "one step with a slow tail: got" + STR$(steps%)
    CheckNear CDBL(v!(LONGSAMPLES)), 1000#, .001#, "its tail taken out too"

    ' A cell whose rise is a lag of 8 readings: 1000 + 100 (1 - e^(-t/8))
    ' from reading 60.  No 10 readings hold more than 71 of the 100, and
    ' 26 of it still comes in the 20 readings after, so the flatness after
    ' the jump is measured from 10 readings past it.  The largest jump is
    ' at reading 70, the step from reading 60 to reading 90 is
    ' 100 (1 - e^-3.75), and the last reading keeps what comes later still:
    ' 1000 + 100 (e^-3.75 - e^-7.5) = 1002.297.
    FOR k% = 1 TO LONGSAMPLES
        v!(k%) = 1000
        IF k% >= 60 THEN v!(k%) = 1000 + 100 * (1 - EXP(-(k% - 60) / 8))
    NEXT k%
    SkRemoveSteps v!(), 1, LONGSAMPLES, 40, steps%
    Check (steps% = 1), "a step with a lagging rise: got" + STR$(steps%)
    CheckNear CDBL(v!(LONGSAMPLES)), 1002.297#, .001#, "nearly all of it taken out"
    CheckNear CDBL(v!(90)), 1000#, .001#, "the readings within it at the level before"

    ' A broad bump of 600 (the LEDs seen in passing) and a narrow one.
    FOR k% = 1 TO LONGSAMPLES
        v!(k%) = 1000 + 600 * EXP(-((k% - 60) / 20) ^ 2)
    NEXT k%
    SkRemoveSteps v!(), 1, LONGSAMPLES, 40, steps%
    Check (steps% = 0), "a broad bump is no step: got" + STR$(steps%)
    CheckNear CDBL(v!(60)), 1600#, .001#, "the broad bump kept"
    FOR k% = 1 TO LONGSAMPLES
        v!(k%) = 1000 + 600 * EXP(-((k% - 60) / 5) ^ 2)
    NEXT k%
    SkRemoveSteps v!(), 1, LONGSAMPLES, 40, steps%
    Check (steps% = 0), "a narrow bump that falls back is no step: got" + STR$(steps%)

    ' A faint bump of 30 at reading 20, then a lamp at 50 and light
    ' drifting down.  The lamp's top stands out by 35 (100 above the
    ' readings before, 35 above the last), more than the bump's 30; with
    ' the step taken out the bump is the peak again.
    FOR k% = 1 TO LONGSAMPLES
        v!(k%) = 1000 + 30 * EXP(-((k% - 20) / 6) ^ 2)
        IF k% >= 50 THEN v!(k%) = 1100 - .5 * (k% - 50)
    NEXT k%
    k% = SkProminentPeak%(v!(), 1, LONGSAMPLES, p!)
    Check (k% = 50), "the lamp's top is the peak before: got" + STR$(k%)
    SkRemoveSteps v!(), 1, LONGSAMPLES, 40, steps%
    k% = SkProminentPeak%(v!(), 1, LONGSAMPLES, p!)
    Check (steps% = 1 AND k% = 20), "the bump is the peak after: got" + STR$(k%)
    CheckNear CDBL(p!), 30#, .01#, "the bump's prominence"
END SUB

' Ten blocks of 0.1 s: the arm starts 0.2 s after the first block starts
' and stops 0.1 s before the last ends, so it moves for 0.7 s.
' A faint broad bump on a steady slope, as drifting room light shows one:
' 12 counts high (a Gaussian of width 15 readings at reading 60) on a fall
' of 2 counts a reading, which is steeper than the bump's own sides (at
' most 12 * SQR(2 / e) / 15 = 0.69 a reading), so the readings only fall.
' The line through readings 30 before and after cancels the slope; the
' height left at 60 is the bump averaged over 60 +- 2 (11.89) less its
' averages 30 away (0.23), 11.66.  A lamp's step is passed over.
SUB TestDetrendedPeak
    DIM v!(1 TO LONGSAMPLES), k%, h!, p!
    FOR k% = 1 TO LONGSAMPLES
        v!(k%) = 1000 - 2 * k% + 12 * EXP(-((k% - 60) / 15) ^ 2)
    NEXT k%
    k% = SkProminentPeak%(v!(), 1, LONGSAMPLES, p!)
    Check (p! < .001), "a bump on a steeper slope has no prominence: got" + STR$(p!)
    k% = SkDetrendedPeak%(v!(), 1, LONGSAMPLES, 30, 2, 40, h!)
    Check (k% = 60), "the bump's middle: got" + STR$(k%)
    CheckNear CDBL(h!), 11.66#, .02#, "the bump's height above the slope"
    ' SkTrendHeight! measures the same at that one reading.
    CheckNear CDBL(SkTrendHeight!(v!(), 60, 30, 2)), 11.66#, .02#, "one reading's height"
    ' On the slope alone every reading lies on its line: height 0.  A spike
    ' of 35 at reading 60 on a flat 0, averaged over 60 +- 2, is 7 above it.
    FOR k% = 1 TO LONGSAMPLES
        v!(k%) = 1000 - 2 * k%
    NEXT k%
    CheckNear CDBL(SkTrendHeight!(v!(), 45, 20, 3)), 0#, .001#, "a reading on a slope"
    FOR k% = 1 TO LONGSAMPLES
        v!(k%) = 0
    NEXT k%
    v!(60) = 35
    CheckNear CDBL(SkTrendHeight!(v!(), 60, 30, 2)), 7#, .001#, "a spike, smoothed"
    FOR k% = 1 TO LONGSAMPLES
        v!(k%) = 1000 - 2 * k%
        IF k% >= 60 THEN v!(k%) = v!(k%) + 100
    NEXT k%
    k% = SkDetrendedPeak%(v!(), 1, LONGSAMPLES, 30, 2, 40, h!)
    Check (h! < .001), "a lamp's step on the slope is no bump: got" + STR$(h!)
    k% = SkDetrendedPeak%(v!(), 1, 50, 30, 2, 40, h!)
    Check (h! = 0 AND k% = 1), "too few readings for the window"
END SUB

SUB TestReadingFraction
    CheckNear CDBL(SkReadingFraction!(1, 10, .1, .2, .1)), 0#, .0001#, "before the arm starts"
    CheckNear CDBL(SkReadingFraction!(6, 10, .1, .2, .1)), .5#, .0001#, "block 6 is mid-move"
    CheckNear CDBL(SkReadingFraction!(4, 10, .1, .2, .1)), .2143#, .0001#, "block 4: 0.15 s of 0.7"
    CheckNear CDBL(SkReadingFraction!(10, 10, .1, .2, .1)), 1#, .0001#, "after the arm stopped"
    CheckNear CDBL(SkReadingFraction!(2, 2, .1, .2, .1)), 1#, .0001#, "a move too short to time"
END SUB

' The moving mean, with the window shrinking at the ends.
SUB TestSmoothed
    DIM v!(1 TO 5), k%
    FOR k% = 1 TO 5
        v!(k%) = k% * k%
    NEXT k%
    CheckNear CDBL(SkSmoothed!(v!(), 1, 5, 3, 1)), 29# / 3#, .0001#, "mean of 4, 9, 16"
    CheckNear CDBL(SkSmoothed!(v!(), 1, 5, 1, 1)), 2.5#, .0001#, "mean of 1, 4 at the start"
    CheckNear CDBL(SkSmoothed!(v!(), 1, 5, 5, 2)), 50# / 3#, .0001#, "mean of 9, 16, 25 at the end"
    CheckNear CDBL(SkSmoothed!(v!(), 1, 5, 2, 0)), 4#, 0#, "no smoothing"
END SUB

' Where a line of sight leaves the 17.5 in shell.  From the shoulder, or
' from a point on the radius looking along it, the line leaves at its own
' pitch.  Looking level from 10 in out and 5 in up it leaves 5 in up:
' sin(elevation) = 5 / 17.5.  Looking 30 degrees down from there it
' meets the shell after 8.645 in (the root of u^2 + 2u(10 cos 30 - 5 sin
' 30) + 125 - 17.5^2 = 0), 0.677 in up and 17.487 in out: 2.218 degrees.
SUB TestSight
    CheckNear CDBL(SkSightElevation!(0, 0, 30, 17.5)), 30#, .001#, "sight from the shoulder"
    CheckNear CDBL(SkSightElevation!(8.927, 3.249, 20, 17.5)), 20#, .01#, "sight along the radius"
    CheckNear CDBL(SkSightElevation!(10, 5, 0, 17.5)), 16.60#, .01#, "level sight"
    CheckNear CDBL(SkSightElevation!(10, 5, -30, 17.5)), 2.218#, .005#, "sight 30 degrees down"
    CheckNear CDBL(SkSightElevation!(0, 0, 90, 17.5)), 90#, .01#, "sight straight up"
END SUB

' Splitting a move: base and lift together, then the base alone.
SUB TestSplitShare
    ' The worn arm's move to its first row: base 1728 half-steps, shoulder
    ' 1180, at sp 220 (1843200 / (256 * 35) = 205.71 half-steps/s).  One
    ' @STEP: 1728 / 205.71 = 8.40 s.  Two: 1180 / 205.71 + 548 / 400 + 0.2
    ' = 5.736 + 1.370 + 0.2 = 7.31 s, so split, 1180 / 1728 = 0.68287 of
    ' the base's turn in the first.
    CheckNear CDBL(SkSplitShare!(1728, 1180, 205.71, 400, .2)), .68287#, .0001#, "a loaded lift with a long base turn is split"
    ' The base turns less than the lift: one @STEP.
    CheckNear CDBL(SkSplitShare!(500, 900, 205.71, 400, .2)), 1#, 0#, "a short base turn is not split"
    ' No load, every joint at 400: one @STEP.
    CheckNear CDBL(SkSplitShare!(1728, 1180, 400, 400, .2)), 1#, 0#, "one rate for all is not split"
    ' One: 1000 / 200 = 5.0 s; two: 980 / 200 + 20 / 400 + 0.2 = 5.15 s.
    CheckNear CDBL(SkSplitShare!(1000, 980, 200, 400, .2)), 1#, 0#, "a split that saves less than it costs"
    ' Nothing but the base moves: nothing to do together, one @STEP.
    CheckNear CDBL(SkSplitShare!(2000, 0, 200, 400, .2)), 1#, 0#, "nothing but the base"
END SUB
