' TSEEKER.BAS - built by "python -m labrun.flatten build"
' from TESTS/SRC/TSEEKER.BAS with LIB/SEEKER.BAS, LIB/TESTKIT.BAS.
' Edit those files and build again, or edit this one and run
' "python -m labrun.flatten split": it puts every part back into its
' file by the ==== marker lines, so leave the markers as they are.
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
'==== TESTS/SRC/TSEEKER.BAS: heading and DECLAREs ====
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
'==== LIB/TESTKIT.BAS: module-level code ====

DIM SHARED TestPassed AS INTEGER
DIM SHARED TestFailed AS INTEGER
'==== TESTS/SRC/TSEEKER.BAS: module-level code ====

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
'==== TESTS/SRC/TSEEKER.BAS: SUBs and FUNCTIONs ====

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
