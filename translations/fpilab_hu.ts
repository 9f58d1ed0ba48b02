<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="hu_HU">
<context>
    <name>Animate</name>
    <message>
        <source>fpisim: interrupted after %1 cycles, before the animation: no animation written</source>
        <translation>fpisim: megszakítva %1 ciklus után, az animáció előtt: animáció nem készült</translation>
    </message>
    <message>
        <source>fpisim: interrupted after %1 cycles, before the animation: no animation written (the cycles computed are in --out)</source>
        <translation>fpisim: megszakítva %1 ciklus után, az animáció előtt: animáció nem készült (a kiszámolt ciklusok a --out könyvtárban vannak)</translation>
    </message>
    <message>
        <source>fpisim: interrupted before the first frame: no animation written</source>
        <translation>fpisim: megszakítva az első képkocka előtt: animáció nem készült</translation>
    </message>
    <message>
        <source>fpisim: interrupted: the first %1 of %2 frames (t = 0 to %3 s) are written to %4</source>
        <translation>fpisim: megszakítva: a(z) %2 képkockából az első %1 (t = 0 … %3 s) ide került: %4</translation>
    </message>
    <message>
        <source>%1 (%2): %3, %4 cycles</source>
        <translation>%1 (%2): %3, %4 ciklus</translation>
    </message>
    <message>
        <source>diverged</source>
        <translation>divergált</translation>
    </message>
    <message>
        <source>completed</source>
        <translation>lefutott</translation>
    </message>
    <message>
        <source>animation: %1 frames of %2x%3 at %4 frames/s, speed %5 (%6 s): written to %7</source>
        <translation>animáció: %1 képkocka, %2x%3, %4 képkocka/s, sebesség %5 (%6 s): ide került: %7</translation>
    </message>
</context>
<context>
    <name>Animation</name>
    <message>
        <source>MP4 needs FFmpeg&apos;s libraries, which this build of FPI Lab was made without; write a .gif</source>
        <translation>az MP4-hez az FFmpeg könyvtárai kellenek, amelyek nélkül ez az FPI Lab készült; írjon .gif fájlt</translation>
    </message>
    <message>
        <source>no plot chosen</source>
        <translation>nincs kiválasztott grafikon</translation>
    </message>
    <message>
        <source>the frame rate must be from 1 to %1 frames a second%2, got %3</source>
        <translation>a képkockasebesség 1 és %1 képkocka/s között lehet%2, a megadott érték %3</translation>
    </message>
    <message>
        <source> for a GIF</source>
        <translation> GIF esetén</translation>
    </message>
    <message>
        <source>the speed (simulated seconds per second) must be above 0 and at most %1, got %2</source>
        <translation>a sebesség (szimulált másodperc másodpercenként) 0-nál nagyobb és legfeljebb %1 lehet, a megadott érték %2</translation>
    </message>
    <message>
        <source>the size must be from %1×%2 to %3×%4 pixels, got %5×%6</source>
        <translation>a méret %1×%2 és %3×%4 képpont között lehet, a megadott érték %5×%6</translation>
    </message>
    <message>
        <source>%1 s at speed %2 and %3 frames a second would be %4 frames, more than %5: raise the speed or lower the frame rate</source>
        <translation>%1 s %2 sebességgel és %3 képkocka/s mellett %4 képkocka lenne, több mint %5: növelje a sebességet vagy csökkentse a képkockasebességet</translation>
    </message>
    <message>
        <source>cannot write &apos;%1&apos;: %2</source>
        <translation>nem írható: &apos;%1&apos;: %2</translation>
    </message>
    <message>
        <source>an animation is a .gif or an .mp4 file</source>
        <translation>az animáció .gif vagy .mp4 fájl lehet</translation>
    </message>
    <message>
        <source>drawing needs a QApplication</source>
        <translation>a rajzoláshoz QApplication kell</translation>
    </message>
    <message>
        <source>there is no run to animate</source>
        <translation>nincs animálható futás</translation>
    </message>
    <message>
        <source>the directory &apos;%1&apos; does not exist</source>
        <translation>a(z) &apos;%1&apos; mappa nem létezik</translation>
    </message>
    <message>
        <source>it is a directory</source>
        <translation>ez egy mappa</translation>
    </message>
</context>
<context>
    <name>AnimationDialog</name>
    <message>
        <source>Export animation</source>
        <translation>Animáció exportálása</translation>
    </message>
    <message>
        <source>default (GIF %1, MP4 %2)</source>
        <translation>alapértelmezett (GIF %1, MP4 %2)</translation>
    </message>
    <message>
        <source> frames/s</source>
        <translation> képkocka/s</translation>
    </message>
    <message>
        <source> simulated s per s</source>
        <translation> szimulált s másodpercenként</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Tallózás…</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>Grafikonok</translation>
    </message>
    <message>
        <source>Frame rate</source>
        <translation>Képkockasebesség</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Sebesség</translation>
    </message>
    <message>
        <source>Size at most (px)</source>
        <translation>Legnagyobb méret (képpont)</translation>
    </message>
    <message>
        <source>Save to</source>
        <translation>Mentés ide</translation>
    </message>
    <message>
        <source>GIF animation (*.gif);;MP4 video (*.mp4)</source>
        <translation>GIF-animáció (*.gif);;MP4-videó (*.mp4)</translation>
    </message>
    <message>
        <source>GIF animation (*.gif)</source>
        <translation>GIF-animáció (*.gif)</translation>
    </message>
    <message>
        <source>the animation was not written</source>
        <translation>az animáció nem készült el</translation>
    </message>
    <message>
        <source>Drawing the animation…</source>
        <translation>Az animáció rajzolása…</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Leállítás</translation>
    </message>
</context>
<context>
    <name>BufferFigure</name>
    <message>
        <source>O = F</source>
        <translation>O = F</translation>
    </message>
    <message>
        <source>D</source>
        <translation>D</translation>
    </message>
    <message>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <source>φ = 0: D lies along O, no rotation.</source>
        <translation>φ = 0: D az O irányába esik, nincs forgatás.</translation>
    </message>
    <message>
        <source>X is turned by λa·φ towards D. To scale (solid) D and X lie on O;
dashed: the angles magnified M = %1 times.</source>
        <translation>X-et λa·φ szöggel forgatjuk D felé. Méretarányosan (folytonos) D és X az O-n fekszik;
szaggatott: a szögek M = %1-szeresre nagyítva.</translation>
    </message>
    <message>
        <source>X is turned by λa·φ towards D (drawn to scale).</source>
        <translation>X-et λa·φ szöggel forgatjuk D felé (méretarányos rajz).</translation>
    </message>
    <message>
        <source>Buffers of the controller</source>
        <translation>A szabályozó pufferei</translation>
    </message>
    <message>
        <source>Buffers at cycle i = %1, t = %2 s</source>
        <translation>Pufferek az i = %1. ciklusban, t = %2 s</translation>
    </message>
    <message>
        <source>buffer index j (1 oldest … L newest)</source>
        <translation>pufferindex j (1 a legrégebbi … L a legújabb)</translation>
    </message>
    <message>
        <source>position (%1)</source>
        <translation>pozíció (%1)</translation>
    </message>
    <message>
        <source>W measured q̃</source>
        <translation>W mért q̃</translation>
    </message>
    <message>
        <source>F = O fitted</source>
        <translation>F = O illesztett</translation>
    </message>
    <message>
        <source>D desired</source>
        <translation>D kívánt</translation>
    </message>
    <message>
        <source>X deformed</source>
        <translation>X deformált</translation>
    </message>
    <message>
        <source>No cycle computed yet</source>
        <translation>Még nincs kiszámított ciklus</translation>
    </message>
    <message>
        <source>q̈ᴰᵉˢ = %1 %2  (kinematic block)</source>
        <translation>q̈ᴰᵉˢ = %1 %2  (kinematikai blokk)</translation>
    </message>
    <message>
        <source>q̈ᴰᵉᶠ = %1 %2  (RFPT, to the model)</source>
        <translation>q̈ᴰᵉᶠ = %1 %2  (RFPT, a modellnek)</translation>
    </message>
    <message>
        <source>q̈ᴰᵉᶠ = %1 %2  (to the model)</source>
        <translation>q̈ᴰᵉᶠ = %1 %2  (a modellnek)</translation>
    </message>
    <message>
        <source>q̈ᴼᵇˢ = %1 %2  (observed, from F)</source>
        <translation>q̈ᴼᵇˢ = %1 %2  (megfigyelt, F-ből)</translation>
    </message>
    <message>
        <source>Non-adaptive controller:
no deformation, q̈ᴰᵉᶠ = q̈ᴰᵉˢ</source>
        <translation>Nem adaptív szabályozó:
nincs deformáció, q̈ᴰᵉᶠ = q̈ᴰᵉˢ</translation>
    </message>
    <message>
        <source>RFPT: no rotation
(it deforms q̈ itself, φ = 0)</source>
        <translation>RFPT: nincs forgatás
(magát q̈-t deformálja, φ = 0)</translation>
    </message>
    <message>
        <source>φ = %1 rad   λa·φ = %2 rad</source>
        <translation>φ = %1 rad   λa·φ = %2 rad</translation>
    </message>
    <message>
        <source>R = %1   λa = %2</source>
        <translation>R = %1   λa = %2</translation>
    </message>
    <message>
        <source>The buffer does not hold L samples yet:
X = D, no rotation</source>
        <translation>A puffer még nem tartalmaz L mintát:
X = D, nincs forgatás</translation>
    </message>
    <message>
        <source>The rotation does not exist here</source>
        <translation>Itt nincs forgatás</translation>
    </message>
    <message>
        <source>Rotation in the plane (e1, e2), method.md §3</source>
        <translation>Forgatás az (e1, e2) síkban, method.md §3</translation>
    </message>
</context>
<context>
    <name>BufferView</name>
    <message>
        <source>Which of the overlaid runs the buffer view shows</source>
        <translation>Az egymásra rajzolt futások közül melyiket mutatja a puffernézet</translation>
    </message>
    <message>
        <source>&lt;b&gt;Buffer view&lt;/b&gt;&lt;br&gt;The controller&apos;s buffers at one cycle: the measured positions W, the fitted (observed) buffer F = O, the desired buffer D and the deformed buffer X, against the buffer index. Beside them the rotation that turns X, in the plane of O and D. While the run streams it shows the newest cycle; pause it (or let it end) to choose a cycle with the slider or by a click on a time plot.</source>
        <translation>&lt;b&gt;Puffernézet&lt;/b&gt;&lt;br&gt;A szabályozó pufferei egy ciklusban: a mért pozíciók W, az illesztett (megfigyelt) puffer F = O, a kívánt puffer D és a deformált puffer X, a pufferindex függvényében. Mellettük a forgatás, amely X-et előállítja, az O és D síkjában. Futás közben a legújabb ciklust mutatja; állítsa meg a futást (vagy várja meg a végét), és a csúszkával vagy egy idődiagramra kattintva válasszon ciklust.</translation>
    </message>
    <message>
        <source>Cycle</source>
        <translation>Ciklus</translation>
    </message>
    <message>
        <source>The cycle whose buffers are shown (when the run is paused or has ended)</source>
        <translation>A ciklus, amelynek pufferei látszanak (ha a futás szünetel vagy véget ért)</translation>
    </message>
    <message>
        <source>Following the run (pause it to choose a cycle)</source>
        <translation>A futást követi (ciklus választásához állítsa meg)</translation>
    </message>
    <message>
        <source>Chosen with the slider below or a click on a time plot</source>
        <translation>Az alábbi csúszkával vagy egy idődiagramra kattintva választva</translation>
    </message>
    <message>
        <source>computing…</source>
        <translation>számítás…</translation>
    </message>
    <message>
        <source>t = %1 s</source>
        <translation>t = %1 s</translation>
    </message>
    <message>
        <source>Export this plot…</source>
        <translation>A grafikon exportálása…</translation>
    </message>
    <message>
        <source>Export the buffer view</source>
        <translation>A puffernézet exportálása</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG image (*.svg);;PDF document (*.pdf)</source>
        <translation>PNG-kép (*.png);;SVG-kép (*.svg);;PDF-dokumentum (*.pdf)</translation>
    </message>
    <message>
        <source>Buffer view</source>
        <translation>Puffernézet</translation>
    </message>
</context>
<context>
    <name>EventsEditor</name>
    <message>
        <source>t [s]</source>
        <translation>t [s]</translation>
    </message>
    <message>
        <source>sets</source>
        <translation>beállítja</translation>
    </message>
    <message>
        <source>Changes of parameters during the run: each takes effect at the start of the first cycle with t ≥ its time. Changes made while a paced run is in progress are added here.</source>
        <translation>Paraméterváltozások futás közben: mindegyik az első olyan ciklus elején lép életbe, amelyre t ≥ az időpontja. Az ütemezett futás közben végzett változtatások ide kerülnek.</translation>
    </message>
    <message>
        <source>Add…</source>
        <translation>Hozzáadás…</translation>
    </message>
    <message>
        <source>Edit…</source>
        <translation>Szerkesztés…</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Eltávolítás</translation>
    </message>
    <message>
        <source>Event</source>
        <translation>Esemény</translation>
    </message>
    <message>
        <source>Time t [s]</source>
        <translation>Időpont t [s]</translation>
    </message>
    <message>
        <source>key</source>
        <translation>kulcs</translation>
    </message>
    <message>
        <source>value</source>
        <translation>érték</translation>
    </message>
    <message>
        <source>Add key</source>
        <translation>Kulcs hozzáadása</translation>
    </message>
    <message>
        <source>Remove key</source>
        <translation>Kulcs eltávolítása</translation>
    </message>
</context>
<context>
    <name>FieldTable</name>
    <message>
        <source>Kind</source>
        <translation>Fajta</translation>
    </message>
    <message>
        <source>Add</source>
        <translation>Hozzáadás</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Eltávolítás</translation>
    </message>
</context>
<context>
    <name>HelpPanel</name>
    <message>
        <source>Column</source>
        <translation>Oszlop</translation>
    </message>
    <message>
        <source>Symbol</source>
        <translation>Jel</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Mértékegység</translation>
    </message>
    <message>
        <source>Meaning</source>
        <translation>Jelentés</translation>
    </message>
    <message>
        <source>Key</source>
        <translation>Kulcs</translation>
    </message>
    <message>
        <source>Values</source>
        <translation>Értékek</translation>
    </message>
    <message>
        <source>Default</source>
        <translation>Alapérték</translation>
    </message>
    <message>
        <source>an integer &gt;= %1</source>
        <translation>egész szám, &gt;= %1</translation>
    </message>
    <message>
        <source>a list</source>
        <translation>lista</translation>
    </message>
    <message>
        <source>An event may change it.</source>
        <translation>Esemény megváltoztathatja.</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Fajta</translation>
    </message>
    <message>
        <source>Restoring force</source>
        <translation>Visszatérítő erő</translation>
    </message>
    <message>
        <source>The help text is missing from this build.</source>
        <translation>A súgó szövege hiányzik ebből a változatból.</translation>
    </message>
</context>
<context>
    <name>KickControl</name>
    <message>
        <source>Kick</source>
        <translation>Lökés</translation>
    </message>
    <message>
        <source>&lt;b&gt;Kick&lt;/b&gt;&lt;br&gt;A pulse force on the plant, of this amplitude and width, from the current time of the run in progress on (&quot;a finger on the axle&quot;). It is added to the scenario&apos;s disturbance list, so saving the scenario keeps it; the run is not restarted.</source>
        <translation>&lt;b&gt;Lökés&lt;/b&gt;&lt;br&gt;Ekkora amplitúdójú és szélességű impulzuserő a szakaszon, a folyamatban lévő futás aktuális időpontjától („egy ujj a tengelyen”). A forgatókönyv zavarási listájához adódik, így a forgatókönyv mentése megőrzi; a futás nem indul újra.</translation>
    </message>
    <message>
        <source>Amplitude of the kick (N; a torque in N·m for the pendulum)</source>
        <translation>A lökés amplitúdója (N; ingánál nyomaték N·m-ben)</translation>
    </message>
    <message>
        <source>How long the kick lasts (ms)</source>
        <translation>A lökés időtartama (ms)</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <source>Values under the mouse cursor</source>
        <translation>Az egérmutató alatti értékek</translation>
    </message>
    <message>
        <source>Simulated time of the run so far, of its duration T</source>
        <translation>A futás eddigi szimulált ideje a T időtartamból</translation>
    </message>
    <message>
        <source>&amp;Open scenario…</source>
        <translation>Forgatókönyv &amp;megnyitása…</translation>
    </message>
    <message>
        <source>&amp;Save scenario…</source>
        <translation>Forgatókönyv &amp;mentése…</translation>
    </message>
    <message>
        <source>Save the current scenario as JSON</source>
        <translation>Az aktuális forgatókönyv mentése JSON-ként</translation>
    </message>
    <message>
        <source>&amp;Export data (CSV)…</source>
        <translation>&amp;Adatok exportálása (CSV)…</translation>
    </message>
    <message>
        <source>Export &amp;figures…</source>
        <translation>Á&amp;brák exportálása…</translation>
    </message>
    <message>
        <source>Save one plot or all six as PNG, SVG or PDF</source>
        <translation>Egy vagy mind a hat grafikon mentése PNG, SVG vagy PDF formátumban</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Kilépés</translation>
    </message>
    <message>
        <source>Close the window</source>
        <translation>Az ablak bezárása</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Futtatás</translation>
    </message>
    <message>
        <source>Start the run from t = 0, or resume a paused run</source>
        <translation>A futás indítása t = 0-tól, vagy a szüneteltetett futás folytatása</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Szünet</translation>
    </message>
    <message>
        <source>Pause or resume the run</source>
        <translation>A futás szüneteltetése vagy folytatása</translation>
    </message>
    <message>
        <source>Run / pause</source>
        <translation>Futtatás / szünet</translation>
    </message>
    <message>
        <source>Pause a running run, otherwise run</source>
        <translation>Futás közben szünet, egyébként indítás</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Leállítás</translation>
    </message>
    <message>
        <source>End the run here; the plots keep what was computed</source>
        <translation>A futás befejezése itt; a grafikonok megtartják a kiszámított részt</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>Újraindítás</translation>
    </message>
    <message>
        <source>Restart the run from t = 0 and reset the plot views</source>
        <translation>A futás újraindítása t = 0-tól és a grafikonnézetek visszaállítása</translation>
    </message>
    <message>
        <source>Reset plot &amp;views</source>
        <translation>Grafikon&amp;nézetek visszaállítása</translation>
    </message>
    <message>
        <source>Undo zoom and pan in every plot</source>
        <translation>Nagyítás és eltolás visszavonása minden grafikonon</translation>
    </message>
    <message>
        <source>&amp;About FPI Lab</source>
        <translation>Az FPI Lab &amp;névjegye</translation>
    </message>
    <message>
        <source>Version and reference</source>
        <translation>Verzió és hivatkozás</translation>
    </message>
    <message>
        <source>About FPI Lab</source>
        <translation>Az FPI Lab névjegye</translation>
    </message>
    <message>
        <source>&lt;b&gt;FPI Lab %1&lt;/b&gt;&lt;p&gt;Simulator of the fixed point iteration-based adaptive controller in its multiple-components form (abstract rotation), controlling a time-delayed van der Pol oscillator through an imprecise model.&lt;/p&gt;&lt;p&gt;Method: “Multiple Components Fixed Point Iteration in the Adaptive Control of Single Variable 2nd Order Systems”, J. K. Tar’s school, Óbuda University.&lt;/p&gt;</source>
        <translation>&lt;b&gt;FPI Lab %1&lt;/b&gt;&lt;p&gt;A fixpont-iteráción alapuló adaptív szabályozó többkomponensű (absztrakt forgatásos) változatának szimulátora, amely egy késleltetett van der Pol-oszcillátort szabályoz pontatlan modell segítségével.&lt;/p&gt;&lt;p&gt;Módszer: „Multiple Components Fixed Point Iteration in the Adaptive Control of Single Variable 2nd Order Systems”, Tar József iskolája, Óbudai Egyetem.&lt;/p&gt;</translation>
    </message>
    <message>
        <source> Speed </source>
        <translation> Sebesség </translation>
    </message>
    <message>
        <source>&lt;b&gt;Speed&lt;/b&gt;&lt;br&gt;Simulated time per wall-clock time. &quot;As fast as possible&quot; computes a whole run at once (a default run of 10 000 cycles takes milliseconds), so a parameter change shows its effect immediately; the real-time speeds let you watch a run unfold. Changing the speed does not restart the run.</source>
        <translation>&lt;b&gt;Sebesség&lt;/b&gt;&lt;br&gt;Szimulált idő valós időegységenként. A „Lehető leggyorsabban” egyszerre számol ki egy teljes futást (egy 10 000 ciklusos alapfutás ezredmásodpercekig tart), így egy paraméter változtatásának hatása azonnal látszik; a valós idejű sebességekkel végig lehet követni a futást. A sebesség változtatása nem indítja újra a futást.</translation>
    </message>
    <message>
        <source>  Controller </source>
        <translation>  Szabályozó </translation>
    </message>
    <message>
        <source>Adaptive</source>
        <translation>Adaptív</translation>
    </message>
    <message>
        <source>Non-adaptive</source>
        <translation>Nem adaptív</translation>
    </message>
    <message>
        <source>Both (twins, same noise)</source>
        <translation>Mindkettő (ikrek, azonos zaj)</translation>
    </message>
    <message>
        <source>A kick needs a run in progress (Run at a real-time speed)</source>
        <translation>A lökéshez folyamatban lévő futás kell (futtatás valós idejű sebességgel)</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Paraméterek</translation>
    </message>
    <message>
        <source>Metrics</source>
        <translation>Mérőszámok</translation>
    </message>
    <message>
        <source>Help</source>
        <translation>Súgó</translation>
    </message>
    <message>
        <source>Stability map</source>
        <translation>Stabilitási térkép</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Súgó</translation>
    </message>
    <message>
        <source>Show the explanation of the method, the plots and the symbols (F1)</source>
        <translation>A módszer, a grafikonok és a jelölések magyarázata (F1)</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Fájl</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>F&amp;uttatás</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Nézet</translation>
    </message>
    <message>
        <source>Stability &amp;map…</source>
        <translation>Stabilitási &amp;térkép…</translation>
    </message>
    <message>
        <source>Heat map of the rms error over two parameters of the current scenario</source>
        <translation>Az rms hiba hőtérképe az aktuális forgatókönyv két paramétere szerint</translation>
    </message>
    <message>
        <source>Not run: %1</source>
        <translation>Nem futott: %1</translation>
    </message>
    <message>
        <source>Invalid parameters — the plots show the last valid run</source>
        <translation>Érvénytelen paraméterek — a grafikonok az utolsó érvényes futást mutatják</translation>
    </message>
    <message>
        <source>Changed during the run: it goes on with the new values from the next cycle</source>
        <translation>Futás közben módosítva: a következő ciklustól az új értékekkel folytatódik</translation>
    </message>
    <message>
        <source>preset %1</source>
        <translation>%1 előbeállítás</translation>
    </message>
    <message>
        <source>custom scenario</source>
        <translation>egyéni forgatókönyv</translation>
    </message>
    <message>
        <source>FPI Lab — %1 (%2)</source>
        <translation>FPI Lab — %1 (%2)</translation>
    </message>
    <message>
        <source>Not loaded from the map: %1</source>
        <translation>Nem töltődött be a térképről: %1</translation>
    </message>
    <message>
        <source>t = %1 s of %2 s</source>
        <translation>t = %1 s / %2 s</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>Kész</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>Szüneteltetve</translation>
    </message>
    <message>
        <source>Running at %1× real time</source>
        <translation>Fut %1× valós idejű sebességgel</translation>
    </message>
    <message>
        <source>Running as fast as possible</source>
        <translation>Fut a lehető leggyorsabban</translation>
    </message>
    <message>
        <source>The run failed: %1</source>
        <translation>A futás sikertelen: %1</translation>
    </message>
    <message>
        <source>Stopped at t = %1 s</source>
        <translation>Leállítva: t = %1 s</translation>
    </message>
    <message>
        <source>Ended (diverged) after %1 ms</source>
        <translation>Véget ért (divergált) %1 ms után</translation>
    </message>
    <message>
        <source>Completed in %1 ms</source>
        <translation>Befejeződött %1 ms alatt</translation>
    </message>
    <message>
        <source>%1 run diverged at t = %2 s: %3 — the plots show the %4 computed cycles.</source>
        <translation>%1: a futás divergált, t = %2 s: %3 — a grafikonok a %4 kiszámított ciklust mutatják.</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Folytatás</translation>
    </message>
    <message>
        <source>Not loaded: %1. The previous scenario is kept.</source>
        <translation>Nem töltődött be: %1. Az előző forgatókönyv marad.</translation>
    </message>
    <message>
        <source>Scenario saved to %1</source>
        <translation>Forgatókönyv mentve: %1</translation>
    </message>
    <message>
        <source>there is no run to export yet</source>
        <translation>még nincs exportálható futás</translation>
    </message>
    <message>
        <source>Data written to %1</source>
        <translation>Adatok kiírva: %1</translation>
    </message>
    <message>
        <source>Figure written to %1</source>
        <translation>Ábra kiírva: %1</translation>
    </message>
    <message>
        <source>cannot write figures into &apos;%1&apos;: the directory does not exist</source>
        <translation>nem írhatók ábrák ide: &apos;%1&apos;: a mappa nem létezik</translation>
    </message>
    <message>
        <source>Six figures written to %1</source>
        <translation>Hat ábra kiírva ide: %1</translation>
    </message>
    <message>
        <source>Open scenario</source>
        <translation>Forgatókönyv megnyitása</translation>
    </message>
    <message>
        <source>Scenario (*.json);;All files (*)</source>
        <translation>Forgatókönyv (*.json);;Minden fájl (*)</translation>
    </message>
    <message>
        <source>Save scenario</source>
        <translation>Forgatókönyv mentése</translation>
    </message>
    <message>
        <source>Scenario (*.json)</source>
        <translation>Forgatókönyv (*.json)</translation>
    </message>
    <message>
        <source>Export data</source>
        <translation>Adatok exportálása</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>S&amp;zerkesztés</translation>
    </message>
    <message>
        <source>Buffer view</source>
        <translation>Puffernézet</translation>
    </message>
    <message>
        <source>Export &amp;animation…</source>
        <translation>&amp;Animáció exportálása…</translation>
    </message>
    <message>
        <source>Write the run as it unfolds as an animated GIF or a video</source>
        <translation>A futás kibontakozása animált GIF-ként vagy videóként</translation>
    </message>
    <message>
        <source>the run is still going: wait until it ends, or pause or stop it</source>
        <translation>a futás még tart: várja meg a végét, vagy szüneteltesse, illetve állítsa le</translation>
    </message>
    <message>
        <source>stopped before the first frame: no animation written</source>
        <translation>leállítva az első képkocka előtt: animáció nem készült</translation>
    </message>
    <message>
        <source>Stopped: the first %1 of %2 frames written to %3</source>
        <translation>Leállítva: a(z) %2 képkockából az első %1 ide került: %3</translation>
    </message>
    <message>
        <source>Animation of %1 frames written to %2</source>
        <translation>%1 képkockás animáció ide került: %2</translation>
    </message>
    <message>
        <source>Load a scenario file (JSON, docs/method.md §6)</source>
        <translation>Forgatókönyvfájl betöltése (JSON, docs/method.md §6)</translation>
    </message>
    <message>
        <source>Write the recorded channels of the run as trajectory CSV (docs/method.md §7)</source>
        <translation>A futás rögzített csatornáinak kiírása trajektória-CSV-ként (docs/method.md §7)</translation>
    </message>
    <message>
        <source>docs/method.md §7 metrics of each run so far, side by side for twins</source>
        <translation>Az egyes futások eddigi mérőszámai (docs/method.md §7), ikreknél egymás mellett</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Eszközök</translation>
    </message>
    <message>
        <source>&amp;Tune…</source>
        <translation>&amp;Hangolás…</translation>
    </message>
    <message>
        <source>Not applied from the tune: %1</source>
        <translation>Nem került át a hangolásból: %1</translation>
    </message>
    <message>
        <source>All %1 controllers</source>
        <extracomment>the controller menu&apos;s entry that runs the non-adaptive controller and every deformation; %1 is how many</extracomment>
        <translation>Mind a(z) %1 szabályozó</translation>
    </message>
    <message>
        <source>&lt;b&gt;Controller&lt;/b&gt; (controller.adaptive, controller.deformation)&lt;br&gt;Adaptive: the chosen deformation (controller.deformation) adapts the desired acceleration. Non-adaptive: the approximate model gets q̈ᴰᵉˢ unchanged. Both: the two run side by side with the same measurement noise and are overlaid in every plot. All controllers: %1 on the same noise and events, with their metrics divided by the non-adaptive ones.</source>
        <translation>&lt;b&gt;Szabályozó&lt;/b&gt; (controller.adaptive, controller.deformation)&lt;br&gt;Adaptív: a választott deformáció (controller.deformation) adaptálja a kívánt gyorsulást. Nem adaptív: a közelítő modell változatlanul kapja a q̈ᴰᵉˢ-t. Mindkettő: a kettő egymás mellett fut azonos mérési zajjal, és minden grafikonon egymásra rajzolódik. Minden szabályozó: %1 azonos zajjal és eseményekkel, mérőszámaikat a nem adaptív mérőszámaival osztva.</translation>
    </message>
</context>
<context>
    <name>MapView</name>
    <message>
        <source>Parameter</source>
        <translation>Paraméter</translation>
    </message>
    <message>
        <source>from</source>
        <translation>ettől</translation>
    </message>
    <message>
        <source>to</source>
        <translation>eddig</translation>
    </message>
    <message>
        <source>step</source>
        <translation>lépés</translation>
    </message>
    <message>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <source>Compute map</source>
        <translation>Térkép számítása</translation>
    </message>
    <message>
        <source>Run every combination of the two ranges from the current scenario, in parallel</source>
        <translation>A két tartomány minden kombinációjának futtatása az aktuális forgatókönyvből, párhuzamosan</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Mégse</translation>
    </message>
    <message>
        <source>%v of %m runs</source>
        <translation>%v / %m futás</translation>
    </message>
    <message>
        <source>Choose two parameters and their ranges, then compute the map.</source>
        <translation>Válasszon két paramétert és tartományukat, majd számítsa ki a térképet.</translation>
    </message>
    <message>
        <source>rms tracking error of each combination (log colour scale); × diverged; ○ the current scenario. Click a cell to run the simulation with its two values.</source>
        <translation>Az egyes kombinációk rms követési hibája (logaritmikus színskála); × divergált; ○ az aktuális forgatókönyv. Egy cellára kattintva a szimuláció annak két értékével fut.</translation>
    </message>
    <message>
        <source>choose two different parameters for x and y</source>
        <translation>x-hez és y-hoz két különböző paramétert válasszon</translation>
    </message>
    <message>
        <source>%1 × %2 = %3 cells; the map computes at most %4 — widen the steps or narrow the ranges</source>
        <translation>%1 × %2 = %3 cella; a térkép legfeljebb %4 cellát számol — növelje a lépéseket vagy szűkítse a tartományokat</translation>
    </message>
    <message>
        <source>there is no scenario to map</source>
        <translation>nincs forgatókönyv a térképhez</translation>
    </message>
    <message>
        <source>Not computed: %1</source>
        <translation>Nem számolódott: %1</translation>
    </message>
    <message>
        <source>Computing %1 runs…</source>
        <translation>%1 futás számítása…</translation>
    </message>
    <message>
        <source>Cancelled: %1 of %2 runs computed (grey cells were not run).</source>
        <translation>Megszakítva: %2 futásból %1 számolódott ki (a szürke cellák nem futottak).</translation>
    </message>
    <message>
        <source>%1 runs in %2 s. Click a cell to run the simulation with its values.</source>
        <translation>%1 futás %2 s alatt. Egy cellára kattintva a szimuláció annak értékeivel fut.</translation>
    </message>
    <message>
        <source>The scenario key on this axis (docs/method.md §6)</source>
        <translation>A tengelyhez tartozó forgatókönyvkulcs (docs/method.md §6)</translation>
    </message>
    <message>
        <source>tuned points (%1)</source>
        <translation>hangolt pontok (%1)</translation>
    </message>
    <message>
        <source>best of the tune</source>
        <translation>a hangolás legjobbja</translation>
    </message>
</context>
<context>
    <name>MetricsPanel</name>
    <message>
        <source>status</source>
        <translation>állapot</translation>
    </message>
    <message>
        <source>cycles</source>
        <translation>ciklusok</translation>
    </message>
    <message>
        <source>control cycles computed</source>
        <translation>kiszámított szabályozási ciklusok</translation>
    </message>
    <message>
        <source>rms error</source>
        <translation>rms hiba</translation>
    </message>
    <message>
        <source>root mean square of e = qᴺ − q (exact q)</source>
        <translation>e = qᴺ − q négyzetes középértéke (pontos q)</translation>
    </message>
    <message>
        <source>max |e|</source>
        <translation>max |e|</translation>
    </message>
    <message>
        <source>largest tracking error</source>
        <translation>legnagyobb követési hiba</translation>
    </message>
    <message>
        <source>IAE</source>
        <translation>IAE</translation>
    </message>
    <message>
        <source>integrated absolute error Σ|e|·δt</source>
        <translation>integrált abszolút hiba Σ|e|·δt</translation>
    </message>
    <message>
        <source>ISE</source>
        <translation>ISE</translation>
    </message>
    <message>
        <source>integrated squared error Σe²·δt</source>
        <translation>integrált négyzetes hiba Σe²·δt</translation>
    </message>
    <message>
        <source>rms u</source>
        <translation>rms u</translation>
    </message>
    <message>
        <source>root mean square of the control force</source>
        <translation>a vezérlő erő négyzetes középértéke</translation>
    </message>
    <message>
        <source>max |u|</source>
        <translation>max |u|</translation>
    </message>
    <message>
        <source>largest control force</source>
        <translation>legnagyobb vezérlő erő</translation>
    </message>
    <message>
        <source>control effort</source>
        <translation>beavatkozási energia</translation>
    </message>
    <message>
        <source>Σu²·δt</source>
        <translation>Σu²·δt</translation>
    </message>
    <message>
        <source>diverged at</source>
        <translation>divergencia ideje</translation>
    </message>
    <message>
        <source>run</source>
        <translation>futás</translation>
    </message>
    <message>
        <source>ratio</source>
        <translation>arány</translation>
    </message>
    <message>
        <source>%1 ÷</source>
        <translation>%1 ÷</translation>
    </message>
    <message>
        <source>%1 ÷ %2: below 1 where the %1 run has the smaller value</source>
        <translation>%1 ÷ %2: 1 alatti, ahol a(z) %1 futás értéke a kisebb</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>leállítva</translation>
    </message>
    <message>
        <source>running</source>
        <translation>fut</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>ok</source>
        <translation>rendben</translation>
    </message>
    <message>
        <source>diverged</source>
        <translation>divergált</translation>
    </message>
    <message>
        <source>diverged at t = %1 s: %2</source>
        <translation>divergált: t = %1 s, %2</translation>
    </message>
    <message>
        <source>%1; under each value its ratio %1 ÷ %2 (below 1 where the %1 run has the smaller value)</source>
        <translation>%1; minden érték alatt a %1 ÷ %2 arány (1 alatti, ahol a(z) %1 futás értéke a kisebb)</translation>
    </message>
    <message>
        <source>running, ok, stopped, or diverged at t (docs/method.md §5)</source>
        <translation>fut, rendben, leállítva, vagy divergált t-nél (docs/method.md §5)</translation>
    </message>
    <message>
        <source>t of the cycle that broke a rule of docs/method.md §5</source>
        <translation>annak a ciklusnak a t-je, amely megsértette a docs/method.md §5 egy szabályát</translation>
    </message>
    <message>
        <source>Metrics of docs/method.md §7 over the computed cycles with t ≥ &quot;Metrics from&quot;; they grow while the run streams in.</source>
        <translation>A docs/method.md §7 mérőszámai a kiszámított, t ≥ „Mérőszámok ettől” ciklusokra; a futás közben folyamatosan frissülnek.</translation>
    </message>
    <message>
        <source>rms e</source>
        <comment>short head of the rms error</comment>
        <translation>rms e</translation>
    </message>
    <message>
        <source>Σu²δt</source>
        <comment>short head of the control effort</comment>
        <translation>Σu²δt</translation>
    </message>
    <message>
        <source>t div.</source>
        <comment>short head of &apos;diverged at&apos;</comment>
        <translation>t div.</translation>
    </message>
</context>
<context>
    <name>ParameterHistory</name>
    <message>
        <source>%1 %2 → %3</source>
        <translation>%1 %2 → %3</translation>
    </message>
    <message>
        <source>add event</source>
        <translation>esemény hozzáadása</translation>
    </message>
    <message>
        <source>remove event</source>
        <translation>esemény törlése</translation>
    </message>
    <message>
        <source>edit event</source>
        <translation>esemény szerkesztése</translation>
    </message>
    <message>
        <source>add disturbance</source>
        <translation>zavarás hozzáadása</translation>
    </message>
    <message>
        <source>remove disturbance</source>
        <translation>zavarás törlése</translation>
    </message>
    <message>
        <source>edit disturbance</source>
        <translation>zavarás szerkesztése</translation>
    </message>
    <message>
        <source>add multisine term</source>
        <translation>multiszinusz-tag hozzáadása</translation>
    </message>
    <message>
        <source>remove multisine term</source>
        <translation>multiszinusz-tag törlése</translation>
    </message>
    <message>
        <source>edit multisine term</source>
        <translation>multiszinusz-tag szerkesztése</translation>
    </message>
    <message>
        <source>change of parameters</source>
        <translation>paraméterek módosítása</translation>
    </message>
    <message numerus="yes">
        <source>%n parameters</source>
        <translation>
            <numerusform>%n paraméter</numerusform>
        </translation>
    </message>
    <message>
        <source>load scenario</source>
        <translation>forgatókönyv betöltése</translation>
    </message>
    <message>
        <source>load %1</source>
        <translation>%1 betöltése</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Visszavonás:</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Újra:</translation>
    </message>
</context>
<context>
    <name>ParameterPanel</name>
    <message>
        <source>Controller</source>
        <translation>Szabályozó</translation>
    </message>
    <message>
        <source>Timing &amp;&amp; noise</source>
        <translation>Időzítés &amp;&amp; zaj</translation>
    </message>
    <message>
        <source>Plant (exact)</source>
        <translation>Szakasz (pontos)</translation>
    </message>
    <message>
        <source>Model (approximate)</source>
        <translation>Modell (közelítő)</translation>
    </message>
    <message>
        <source>Nominal trajectory</source>
        <translation>Névleges trajektória</translation>
    </message>
    <message>
        <source>Disturbance forces</source>
        <translation>Zavaró erők</translation>
    </message>
    <message>
        <source>Events</source>
        <translation>Események</translation>
    </message>
    <message>
        <source>The imprecise model the controller computes its force from (hatted symbols)</source>
        <translation>A pontatlan modell, amelyből a szabályozó az erőt számítja (kalapos jelölések)</translation>
    </message>
    <message>
        <source>an integer &gt;= %1</source>
        <translation>egész szám, &gt;= %1</translation>
    </message>
    <message>
        <source> An event may change it during a run.</source>
        <translation> Futás közben esemény megváltoztathatja.</translation>
    </message>
    <message>
        <source>Custom</source>
        <translation>Egyéni</translation>
    </message>
    <message>
        <source>— the seed paper —</source>
        <translation>— a kiinduló cikk —</translation>
    </message>
    <message>
        <source>— beyond the paper —</source>
        <translation>— a cikken túl —</translation>
    </message>
    <message>
        <source>Seed paper figures %1: %2</source>
        <translation>A kiinduló cikk ábrái (%1): %2</translation>
    </message>
    <message>
        <source>Preset</source>
        <translation>Előbeállítás</translation>
    </message>
    <message>
        <source>Beyond the paper — %1</source>
        <translation>A cikken túl — %1</translation>
    </message>
    <message>
        <source>Seed figures %1 — %2</source>
        <translation>A cikk ábrái (%1) — %2</translation>
    </message>
    <message>
        <source>Parameters edited by hand or loaded from a file.</source>
        <translation>Kézzel szerkesztett vagy fájlból betöltött paraméterek.</translation>
    </message>
    <message>
        <source>The fixed point iteration-based adaptive controller (docs/method.md §2, §3, §9.2)</source>
        <translation>A fixpont-iteráción alapuló adaptív szabályozó (docs/method.md §2, §3, §9.2)</translation>
    </message>
    <message>
        <source>Control cycle, run length and measurement noise (docs/method.md §2, §4)</source>
        <translation>Szabályozási ciklus, futáshossz és mérési zaj (docs/method.md §2, §4)</translation>
    </message>
    <message>
        <source>The system that is really controlled (docs/method.md §1, §9.1)</source>
        <translation>A ténylegesen szabályozott rendszer (docs/method.md §1, §9.1)</translation>
    </message>
    <message>
        <source>The motion to track (docs/method.md §2, §9.4)</source>
        <translation>A követendő mozgás (docs/method.md §2, §9.4)</translation>
    </message>
    <message>
        <source>Forces on the plant that the model does not know (docs/method.md §9.3)</source>
        <translation>A szakaszra ható erők, amelyeket a modell nem ismer (docs/method.md §9.3)</translation>
    </message>
    <message>
        <source>Changes of parameters during the run (docs/method.md §9.3)</source>
        <translation>Paraméterváltozások futás közben (docs/method.md §9.3)</translation>
    </message>
    <message>
        <source>&lt;b&gt;Preset&lt;/b&gt;&lt;br&gt;The simulations of the seed paper (docs/method.md §8) and twelve beyond it (§9.5). Choosing one replaces every parameter and restarts the run; editing any parameter afterwards shows &quot;Custom&quot;.</source>
        <translation>&lt;b&gt;Előbeállítás&lt;/b&gt;&lt;br&gt;A kiinduló cikk szimulációi (docs/method.md §8) és tizenkettő azon túl (§9.5). Kiválasztása minden paramétert lecserél és újraindítja a futást; ha utána bármelyik paramétert módosítja, az „Egyéni” jelenik meg.</translation>
    </message>
</context>
<context>
    <name>PlotPanel</name>
    <message>
        <source>Drag to pan, wheel to zoom (over an axis: that axis only), double-click to reset the view; click a legend entry to hide or show its curve; right-click for more.</source>
        <translation>Húzással eltolás, görgővel nagyítás (tengely fölött csak azt a tengelyt), dupla kattintással a nézet visszaállítása; a jelmagyarázat egy elemére kattintva a görbe elrejthető vagy megjeleníthető; jobb kattintással további lehetőségek.</translation>
    </message>
    <message>
        <source>Reset view</source>
        <translation>Nézet visszaállítása</translation>
    </message>
    <message>
        <source>Reset all views</source>
        <translation>Minden nézet visszaállítása</translation>
    </message>
    <message>
        <source>Show all curves</source>
        <translation>Minden görbe megjelenítése</translation>
    </message>
    <message>
        <source>Export this plot…</source>
        <translation>A grafikon exportálása…</translation>
    </message>
    <message>
        <source>(cursor at %1)</source>
        <translation>(a mutató helye: %1)</translation>
    </message>
</context>
<context>
    <name>Presentation</name>
    <message>
        <source>×%1</source>
        <translation>×%1</translation>
    </message>
    <message>
        <source>&amp;Presentation mode</source>
        <translation>&amp;Bemutató mód</translation>
    </message>
    <message>
        <source>Full screen with larger text and lines, and only the plots chosen (F11)</source>
        <translation>Teljes képernyő nagyobb szöveggel és vonalakkal, csak a kiválasztott grafikonokkal (F11)</translation>
    </message>
    <message>
        <source>Leave presentation mode</source>
        <translation>Kilépés a bemutató módból</translation>
    </message>
    <message>
        <source>&amp;Next page of plots</source>
        <translation>&amp;Következő grafikonoldal</translation>
    </message>
    <message>
        <source>P&amp;revious page of plots</source>
        <translation>&amp;Előző grafikonoldal</translation>
    </message>
    <message>
        <source>Presentation &amp;settings</source>
        <translation>Bemutató &amp;beállításai</translation>
    </message>
    <message>
        <source>Size of text and lines</source>
        <translation>Szöveg és vonalak mérete</translation>
    </message>
    <message>
        <source>Plots per screen</source>
        <translation>Grafikonok képernyőnként</translation>
    </message>
    <message numerus="yes">
        <source>%n plot(s)</source>
        <translation>
            <numerusform>%n grafikon</numerusform>
        </translation>
    </message>
    <message>
        <source>Plots &amp;shown</source>
        <translation>&amp;Megjelenített grafikonok</translation>
    </message>
    <message>
        <source>All plots</source>
        <translation>Minden grafikon</translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation>%1. oldal / %2</translation>
    </message>
    <message>
        <source>&amp;Plots</source>
        <translation>&amp;Grafikonok</translation>
    </message>
    <message>
        <source>Plots to a page</source>
        <translation>Grafikonok oldalanként</translation>
    </message>
    <message>
        <source>&amp;Auto: as many as stay readable</source>
        <translation>&amp;Automatikus: ahány olvasható marad</translation>
    </message>
    <message>
        <source>As many plots to a page as keep every plot&apos;s data area at least %1 × %2 px at the window&apos;s size</source>
        <translation>Oldalanként annyi grafikon, hogy mindegyik adatterülete legalább %1 × %2 képpont maradjon az ablak méreténél</translation>
    </message>
</context>
<context>
    <name>QCommandLineParser</name>
    <message>
        <source>Usage: %1</source>
        <translation>Használat: %1</translation>
    </message>
    <message>
        <source>[options]</source>
        <translation>[kapcsolók]</translation>
    </message>
    <message>
        <source>Options:</source>
        <translation>Kapcsolók:</translation>
    </message>
    <message>
        <source>Unknown option &apos;%1&apos;.</source>
        <translation>Ismeretlen kapcsoló: &apos;%1&apos;.</translation>
    </message>
    <message>
        <source>Unknown options: %1.</source>
        <translation>Ismeretlen kapcsolók: %1.</translation>
    </message>
    <message>
        <source>Missing value after &apos;%1&apos;.</source>
        <translation>Hiányzik az érték ez után: &apos;%1&apos;.</translation>
    </message>
    <message>
        <source>Unexpected value after &apos;%1&apos;.</source>
        <translation>Váratlan érték ez után: &apos;%1&apos;.</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>last session</source>
        <translation>legutóbbi munkamenet</translation>
    </message>
    <message>
        <source>default scenario</source>
        <translation>alapértelmezett forgatókönyv</translation>
    </message>
    <message>
        <source>%1 — %2 is not shown; this is the default scenario.</source>
        <translation>%1 — a(z) %2 nem jeleníthető meg; ez az alapértelmezett forgatókönyv.</translation>
    </message>
</context>
<context>
    <name>RunStrip</name>
    <message>
        <source>Controllers:</source>
        <translation>Szabályozók:</translation>
    </message>
    <message>
        <source>Colour says which controller, line style which quantity. Click a controller to hide or show it in every plot.</source>
        <translation>A szín a szabályozót, a vonal stílusa a mennyiséget jelöli. Egy szabályozóra kattintva az minden grafikonon elrejthető vagy megjeleníthető.</translation>
    </message>
    <message>
        <source>%1: shown in every plot; click to hide it</source>
        <translation>%1: minden grafikonon látható; kattintásra elrejthető</translation>
    </message>
    <message>
        <source>%1: hidden; click to show it again</source>
        <translation>%1: elrejtve; kattintásra újra látható</translation>
    </message>
</context>
<context>
    <name>TuneDialog</name>
    <message>
        <source>rms tracking error (rms_error)</source>
        <translation>rms követési hiba (rms_error)</translation>
    </message>
    <message>
        <source>largest tracking error (max_abs_error)</source>
        <translation>legnagyobb követési hiba (max_abs_error)</translation>
    </message>
    <message>
        <source>integral of |error| (iae)</source>
        <translation>a |hiba| integrálja (iae)</translation>
    </message>
    <message>
        <source>integral of error² (ise)</source>
        <translation>a hiba² integrálja (ise)</translation>
    </message>
    <message>
        <source>rms control force (rms_u)</source>
        <translation>rms szabályozó erő (rms_u)</translation>
    </message>
    <message>
        <source>largest control force (max_abs_u)</source>
        <translation>legnagyobb szabályozó erő (max_abs_u)</translation>
    </message>
    <message>
        <source>control effort (control_effort)</source>
        <translation>beavatkozási ráfordítás (control_effort)</translation>
    </message>
    <message>
        <source>an integer &gt;= %1</source>
        <translation>egész szám, &gt;= %1</translation>
    </message>
    <message>
        <source>Tune</source>
        <translation>Hangolás</translation>
    </message>
    <message>
        <source>Parameters to tune and their boxes</source>
        <translation>Hangolandó paraméterek és tartományaik</translation>
    </message>
    <message>
        <source>Objective and budget</source>
        <translation>Célfüggvény és keret</translation>
    </message>
    <message>
        <source>The metric of the run (over t ≥ metrics_from_s) that the tune makes as small as it can; a diverged run counts as +∞</source>
        <translation>A futás mérőszáma (t ≥ metrics_from_s felett), amelyet a hangolás a lehető legkisebbre visz; a divergált futás +∞-nek számít</translation>
    </message>
    <message>
        <source>Minimise</source>
        <translation>Minimalizálandó</translation>
    </message>
    <message>
        <source> points</source>
        <translation> pont</translation>
    </message>
    <message>
        <source>At most this many distinct points are evaluated, each one run per variant</source>
        <translation>Legfeljebb ennyi különböző pont kiértékelése, mindegyik változatonként egy futással</translation>
    </message>
    <message>
        <source>Budget</source>
        <translation>Keret</translation>
    </message>
    <message>
        <source>Variants (robust tuning)</source>
        <translation>Változatok (robusztus hangolás)</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(nincs)</translation>
    </message>
    <message>
        <source>V1,V2,… or START:STOP:STEP</source>
        <translation>É1,É2,… vagy KEZDET:VÉG:LÉPÉS</translation>
    </message>
    <message>
        <source>A key whose values make the variants: every combination of the rows is one variant, and each point is run once per variant</source>
        <translation>Kulcs, amelynek értékei a változatokat adják: a sorok minden kombinációja egy változat, és minden pont változatonként egyszer fut</translation>
    </message>
    <message>
        <source>the worst variant&apos;s objective</source>
        <translation>a legrosszabb változat célértéke</translation>
    </message>
    <message>
        <source>the mean of the variants&apos; objectives</source>
        <translation>a változatok célértékeinek átlaga</translation>
    </message>
    <message>
        <source>A point counts</source>
        <translation>Egy pont értéke</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>F&amp;uttatás</translation>
    </message>
    <message>
        <source>Search the boxes from the current scenario (off the window&apos;s thread)</source>
        <translation>A tartományok átkutatása az aktuális forgatókönyvből (az ablak szálán kívül)</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>&amp;Mégse</translation>
    </message>
    <message>
        <source>Stop after the point in hand; the points found so far are kept</source>
        <translation>Leállítás a folyamatban lévő pont után; az eddig talált pontok megmaradnak</translation>
    </message>
    <message>
        <source>&amp;Apply best</source>
        <translation>A legjobb &amp;alkalmazása</translation>
    </message>
    <message>
        <source>Put the best point&apos;s values into the parameter panel (one undo step)</source>
        <translation>A legjobb pont értékeinek beírása a paraméterpanelbe (egy visszavonási lépés)</translation>
    </message>
    <message>
        <source>C&amp;lose</source>
        <translation>&amp;Bezárás</translation>
    </message>
    <message>
        <source>%v of %m points</source>
        <translation>%v / %m pont</translation>
    </message>
    <message>
        <source>Choose the parameters and their boxes, then run the tune.</source>
        <translation>Válassza ki a paramétereket és tartományaikat, majd futtassa a hangolást.</translation>
    </message>
    <message>
        <source>The objective of every point and the best so far; for two parameters, the points over the box, coloured by their objective, the best ringed</source>
        <translation>Minden pont célértéke és az eddigi legjobb; két paraméternél a pontok a tartomány felett, célértékük szerint színezve, a legjobb bekarikázva</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>Paraméter</translation>
    </message>
    <message>
        <source>from (LO)</source>
        <translation>ettől (LO)</translation>
    </message>
    <message>
        <source>to (HI)</source>
        <translation>eddig (HI)</translation>
    </message>
    <message>
        <source>There is no scenario to tune.</source>
        <translation>Nincs hangolható forgatókönyv.</translation>
    </message>
    <message>
        <source>%1: %2 is outside its rule (%3).</source>
        <translation>%1: a(z) %2 kívül esik a szabályán (%3).</translation>
    </message>
    <message>
        <source>%1: LO %2 must be below HI %3.</source>
        <translation>%1: a LO %2 legyen kisebb a HI %3 értéknél.</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Choose at least one parameter to tune.</source>
        <translation>Válasszon legalább egy hangolandó paramétert.</translation>
    </message>
    <message>
        <source>At most %1 parameters can be tuned at once; %2 are chosen.</source>
        <translation>Egyszerre legfeljebb %1 paraméter hangolható; %2 van kiválasztva.</translation>
    </message>
    <message>
        <source>The budget must be at least 1 point, not %1.</source>
        <translation>A keret legalább 1 pont legyen, nem %1.</translation>
    </message>
    <message>
        <source>Variants of %1: give its values (V1,V2,… or START:STOP:STEP).</source>
        <translation>%1 változatai: adja meg az értékeit (É1,É2,… vagy KEZDET:VÉG:LÉPÉS).</translation>
    </message>
    <message>
        <source>Variants of %1 are given twice: give all its values in one row.</source>
        <translation>%1 változatai kétszer szerepelnek: minden értékét egy sorban adja meg.</translation>
    </message>
    <message>
        <source>Variants of %1: &apos;%2&apos; is not a list V1,V2,… or START:STOP:STEP (%3).</source>
        <translation>%1 változatai: a(z) &apos;%2&apos; nem É1,É2,… lista és nem KEZDET:VÉG:LÉPÉS (%3).</translation>
    </message>
    <message>
        <source>Cannot run: %1</source>
        <translation>Nem futtatható: %1</translation>
    </message>
    <message>
        <source>Tuning: %1 runs per point…</source>
        <translation>Hangolás: pontonként %1 futás…</translation>
    </message>
    <message>
        <source>Cancelling after the point in hand…</source>
        <translation>Megszakítás a folyamatban lévő pont után…</translation>
    </message>
    <message>
        <source>the budget is spent</source>
        <translation>a keret elfogyott</translation>
    </message>
    <message>
        <source>the search converged</source>
        <translation>a keresés konvergált</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>megszakítva</translation>
    </message>
    <message>
        <source>The tune failed: %1</source>
        <translation>A hangolás sikertelen: %1</translation>
    </message>
    <message>
        <source>%1 points, %2 runs: %3.</source>
        <translation>%1 pont, %2 futás: %3.</translation>
    </message>
    <message>
        <source> The points are drawn over the stability map.</source>
        <translation> A pontok a stabilitási térképen is látszanak.</translation>
    </message>
    <message>
        <source>%1 = %2</source>
        <translation>%1 = %2</translation>
    </message>
    <message>
        <source>Tune: %1</source>
        <translation>Hangolás: %1</translation>
    </message>
    <message>
        <source>diverged</source>
        <translation>divergált</translation>
    </message>
    <message>
        <source>Best %1 so far: &lt;b&gt;%2&lt;/b&gt; at %3 (point %4)</source>
        <translation>Az eddigi legjobb %1: &lt;b&gt;%2&lt;/b&gt;, itt: %3 (%4. pont)</translation>
    </message>
    <message>
        <source>The points of the tune appear here as it runs.</source>
        <translation>A hangolás pontjai futás közben itt jelennek meg.</translation>
    </message>
</context>
<context>
    <name>fpi::app</name>
    <message>
        <source>The window or --screenshot: start in presentation mode (full screen; F11 in the window) with every font and line of the plots and panels scaled by SCALE, from 1 to 3 (e.g. 1.5 or 2).</source>
        <translation>Az ablak vagy a --screenshot: indulás bemutató módban (teljes képernyő; az ablakban F11), a grafikonok és panelek minden betűje és vonala SCALE-szeresére nagyítva, 1 és 3 között (pl. 1.5 vagy 2).</translation>
    </message>
    <message>
        <source>With --presentation: N plots to a screen, 1, 2, 4 or 6 (default 4); more plots than fit go on pages (Page Down, Page Up).</source>
        <translation>A --presentation mellett: N grafikon képernyőnként, 1, 2, 4 vagy 6 (alapértelmezés 4); ami nem fér el, további oldalakra kerül (Page Down, Page Up).</translation>
    </message>
    <message>
        <source>With --presentation: start on page N of the plots (from 1).</source>
        <translation>A --presentation mellett: indulás a grafikonok N. oldalán (1-től).</translation>
    </message>
    <message>
        <source>With --screenshot: the window&apos;s size in pixels (default 1600x1000).</source>
        <translation>A --screenshot mellett: az ablak mérete képpontban (alapértelmezés 1600x1000).</translation>
    </message>
    <message>
        <source>
In the window: Ctrl+Z and Ctrl+Shift+Z undo and redo every parameter change (a slider drag, a loaded preset or file is one step; Edit menu); F11 switches presentation mode (View menu: scale, plots per screen, plots shown; Page Down and Page Up flip pages).
</source>
        <translation>
Az ablakban: a Ctrl+Z és a Ctrl+Shift+Z minden paraméterváltozást visszavon, illetve újra végrehajt (egy csúszkahúzás, egy betöltött előbeállítás vagy fájl egy lépés; Szerkesztés menü); az F11 be- és kikapcsolja a bemutató módot (Nézet menü: méret, grafikonok képernyőnként, megjelenített grafikonok; a Page Down és a Page Up lapoz).
</translation>
    </message>
    <message>
        <source>--%1 is for the window and --screenshot, not --headless</source>
        <translation>a --%1 az ablakhoz és a --screenshot-hoz való, nem a --headless-hez</translation>
    </message>
    <message>
        <source>--%1 needs --presentation</source>
        <translation>a --%1 a --presentation mellett adható meg</translation>
    </message>
    <message>
        <source>--screenshot-size needs --screenshot</source>
        <translation>a --screenshot-size a --screenshot mellett adható meg</translation>
    </message>
    <message>
        <source>--presentation must be a scale from %1 to %2, got &apos;%3&apos;</source>
        <translation>a --presentation %1 és %2 közötti nagyítás legyen, kapott érték: &apos;%3&apos;</translation>
    </message>
    <message>
        <source>--layout must be 1, 2, 4 or 6 plots to a screen, got &apos;%1&apos;</source>
        <translation>a --layout 1, 2, 4 vagy 6 grafikon legyen képernyőnként, kapott érték: &apos;%1&apos;</translation>
    </message>
    <message>
        <source>--plots: %1</source>
        <translation>--plots: %1</translation>
    </message>
    <message>
        <source>--page must be a page from 1 to %1 (%2 plots, %3 to a screen), got &apos;%4&apos;</source>
        <translation>a --page 1 és %1 közötti oldal legyen (%2 grafikon, képernyőnként %3), kapott érték: &apos;%4&apos;</translation>
    </message>
    <message>
        <source>--screenshot-size must be WxH with 200 &lt;= W, 150 &lt;= H, both &lt;= 10000, got &apos;%1&apos;</source>
        <translation>a --screenshot-size WxH alakú legyen, 200 &lt;= W, 150 &lt;= H, mindkettő &lt;= 10000, kapott érték: &apos;%1&apos;</translation>
    </message>
    <message>
        <source>With --presentation: the plots shown, comma-separated, of %1 (default all). With --animate: the figures animated, of the same names or all (default trajectory,phase).</source>
        <translation>A --presentation mellett: a megjelenített grafikonok vesszővel elválasztva, ezek közül: %1 (alapértelmezés: mind). A --animate mellett: az animált grafikonok, ugyanezekkel a nevekkel vagy all (alapértelmezés: trajectory,phase).</translation>
    </message>
    <message>
        <source> (see &apos;fpisim --help&apos;)</source>
        <translation> (lásd: &apos;fpisim --help&apos;)</translation>
    </message>
    <message>
        <source>FPI Lab: the fixed point iteration-based adaptive controller (abstract rotation of a buffer of filtered positions) controlling a time-delayed van der Pol oscillator through an imprecise model.</source>
        <translation>FPI Lab: a fixpont-iteráción alapuló adaptív szabályozó (szűrt pozíciók pufferének absztrakt forgatása) egy késleltetett van der Pol-oszcillátort szabályoz pontatlan modell segítségével.</translation>
    </message>
    <message>
        <source>Show this help and exit.</source>
        <translation>Ennek a súgónak a kiírása, majd kilépés.</translation>
    </message>
    <message>
        <source>Show the version and exit.</source>
        <translation>A verzió kiírása, majd kilépés.</translation>
    </message>
    <message>
        <source>Start from the preset NAME (see --list-presets).</source>
        <translation>Indulás a NAME nevű előbeállításból (lásd --list-presets).</translation>
    </message>
    <message>
        <source>Start from the scenario file FILE (JSON).</source>
        <translation>Indulás a FILE forgatókönyvfájlból (JSON).</translation>
    </message>
    <message>
        <source>Override one scenario key, e.g. controller.lambda_a=0.5 (repeatable).</source>
        <translation>Egy forgatókönyvkulcs felülírása, pl. controller.lambda_a=0.5 (többször is megadható).</translation>
    </message>
    <message>
        <source>Run without a window and export into --out.</source>
        <translation>Futás ablak nélkül, exportálás a --out könyvtárba.</translation>
    </message>
    <message>
        <source>Output directory of --headless (created if missing).</source>
        <translation>A --headless kimeneti könyvtára (ha nincs, létrejön).</translation>
    </message>
    <message>
        <source>Comma-separated outputs of --headless: csv,json,png,svg,pdf (default csv,json,png). Each image format writes the six plots and buffer.&lt;format&gt;, the controller&apos;s buffers at the last cycle.</source>
        <translation>A --headless kimenetei vesszővel elválasztva: csv,json,png,svg,pdf (alapértelmezés csv,json,png). Minden képformátum kiírja a hat grafikont és a buffer.&lt;format&gt; fájlt, a szabályozó puffereit az utolsó ciklusban.</translation>
    </message>
    <message>
        <source>Size of exported figures in pixels (default 1200x800).</source>
        <translation>Az exportált ábrák mérete képpontban (alapértelmezés 1200x800).</translation>
    </message>
    <message>
        <source>List the presets with a line of description each.</source>
        <translation>Az előbeállítások listája, mindegyik egysoros leírással.</translation>
    </message>
    <message>
        <source>Open the window, let the run finish, save the window to FILE.png, exit.</source>
        <translation>Az ablak megnyitása, a futás végigvitele, az ablak mentése a FILE.png fájlba, majd kilépés.</translation>
    </message>
    <message>
        <source>The window: start with the adaptive controller and its non-adaptive twin overlaid (same noise).</source>
        <translation>Az ablak: indulás az adaptív szabályozóval és nem adaptív ikerpárjával egymásra rajzolva (azonos zaj).</translation>
    </message>
    <message>
        <source>With --headless: sweep KEY=START:STOP:STEP or KEY=V1,V2,... (repeatable: every combination).</source>
        <translation>A --headless mellett: paraméterpásztázás KEY=START:STOP:STEP vagy KEY=V1,V2,... alakban (többször is megadható: minden kombináció lefut).</translation>
    </message>
    <message>
        <source>Allow a sweep of more than 10000 combinations, and a trajectory.csv of more than 2 GB.</source>
        <translation>10000-nél több kombinációs pásztázás és 2 GB-nál nagyobb trajectory.csv engedélyezése.</translation>
    </message>
    <message>
        <source>With --headless: write every N-th cycle to trajectory.csv (and always the last row); the metrics use every cycle.</source>
        <translation>A --headless mellett: csak minden N-edik ciklus kiírása a trajectory.csv fájlba (és mindig az utolsó sor); a mérőszámok minden ciklust felhasználnak.</translation>
    </message>
    <message>
        <source>With --headless: write only the rows with START &lt;= t &lt;= STOP (s) to trajectory.csv.</source>
        <translation>A --headless mellett: csak a START &lt;= t &lt;= STOP (s) sorok kiírása a trajectory.csv fájlba.</translation>
    </message>
    <message>
        <source>The language of the window, the figures and the report: hu or en (default: the system&apos;s, or the one the window&apos;s menu chose).</source>
        <translation>Az ablak, az ábrák és a jelentés nyelve: hu vagy en (alapértelmezés: a rendszeré, illetve az ablak menüjében legutóbb választott).</translation>
    </message>
    <message>
        <source>With --headless: run the twelve presets of the seed paper and write a reproduction report DIR/index.html.</source>
        <translation>A --headless mellett: a kiinduló cikk tizenkét előbeállításának futtatása és egy reprodukciós jelentés írása a DIR/index.html fájlba.</translation>
    </message>
    <message>
        <source>unexpected argument &apos;%1&apos;</source>
        <translation>váratlan argumentum: &apos;%1&apos;</translation>
    </message>
    <message>
        <source>
Exit status: 0 when the run was made (also when it diverged), 2 for bad input (nothing is written), 1 for anything else (also a run stopped by Ctrl+C or SIGTERM, which writes what it computed).
</source>
        <translation>
Kilépési kód: 0, ha a futás lezajlott (akkor is, ha divergált), 2 hibás bemenetnél (semmi sem íródik ki), 1 minden más esetben (a Ctrl+C-vel vagy SIGTERM-mel leállított futásnál is, amely kiírja, amit addig kiszámított).
</translation>
    </message>
    <message>
        <source>
Scenario keys (for --set KEY=VALUE, --sweep and scenario files; keys marked with a kind exist for that plant or model kind only):
</source>
        <translation>
Forgatókönyvkulcsok (a --set KEY=VALUE, a --sweep és a forgatókönyvfájlok számára; a fajtával jelölt kulcsok csak az adott szakasz- vagy modellfajtánál léteznek):
</translation>
    </message>
    <message>
        <source>--headless and --screenshot exclude each other</source>
        <translation>a --headless és a --screenshot kizárja egymást</translation>
    </message>
    <message>
        <source>--%1 needs --headless</source>
        <translation>a --%1 csak a --headless mellett adható meg</translation>
    </message>
    <message>
        <source>--%1 given more than once</source>
        <translation>a --%1 többször szerepel</translation>
    </message>
    <message>
        <source>give --preset or --scenario, not both</source>
        <translation>a --preset vagy a --scenario közül csak az egyiket adja meg</translation>
    </message>
    <message>
        <source>--lang must be hu or en, got &apos;%1&apos;</source>
        <translation>a --lang értéke hu vagy en lehet, a megadott érték &apos;%1&apos;</translation>
    </message>
    <message>
        <source>--twin is for the window; use --compare with --headless</source>
        <translation>a --twin az ablakhoz való; a --headless mellett a --compare használható</translation>
    </message>
    <message>
        <source>give --twin or --compare, not both</source>
        <translation>a --twin vagy a --compare közül csak az egyiket adja meg</translation>
    </message>
    <message>
        <source>--screenshot needs a file name ending in .png, got &apos;%1&apos;</source>
        <translation>a --screenshot .png végű fájlnevet vár, a megadott érték &apos;%1&apos;</translation>
    </message>
    <message>
        <source>%1 needs --out DIR</source>
        <translation>a %1 csak a --out DIR mellett adható meg</translation>
    </message>
    <message>
        <source>--out needs a directory name</source>
        <translation>a --out könyvtárnevet vár</translation>
    </message>
    <message>
        <source>--out &apos;%1&apos; exists and is not a directory</source>
        <translation>--out: &apos;%1&apos; létezik, és nem könyvtár</translation>
    </message>
    <message>
        <source>--formats: unknown format &apos;%1&apos; (valid: csv, json, png, svg, pdf)</source>
        <translation>--formats: ismeretlen formátum: &apos;%1&apos; (érvényesek: csv, json, png, svg, pdf)</translation>
    </message>
    <message>
        <source>--image-size must be WxH with 200 &lt;= W, 150 &lt;= H, both &lt;= 10000, got &apos;%1&apos;</source>
        <translation>az --image-size WxH alakú legyen, 200 &lt;= W, 150 &lt;= H, mindkettő &lt;= 10000, a megadott érték &apos;%1&apos;</translation>
    </message>
    <message>
        <source>--paper-report runs the presets of the paper: give it no --preset, --scenario, --set, --compare, --sweep, --csv-stride or --csv-window</source>
        <translation>a --paper-report a cikk előbeállításait futtatja: mellé nem adható meg --preset, --scenario, --set, --compare, --sweep, --csv-stride és --csv-window</translation>
    </message>
    <message>
        <source>--compare and --sweep exclude each other</source>
        <translation>a --compare és a --sweep kizárja egymást</translation>
    </message>
    <message>
        <source>%1 selects rows of trajectory.csv, which --sweep does not write</source>
        <translation>a %1 a trajectory.csv sorait választja ki, ezt a --sweep nem írja ki</translation>
    </message>
    <message>
        <source>%1 selects rows of trajectory.csv: it needs csv in --formats</source>
        <translation>a %1 a trajectory.csv sorait választja ki: a --formats listájában szerepelnie kell a csv-nek</translation>
    </message>
    <message>
        <source>--csv-stride must be an integer from 1 to %1, got &apos;%2&apos;</source>
        <translation>a --csv-stride 1 és %1 közötti egész szám legyen, a megadott érték &apos;%2&apos;</translation>
    </message>
    <message>
        <source>--csv-window must be START:STOP, two finite times in seconds, got &apos;%1&apos;</source>
        <translation>a --csv-window START:STOP alakú legyen, két véges időpont másodpercben, a megadott érték &apos;%1&apos;</translation>
    </message>
    <message>
        <source>--csv-window %1: START must not be after STOP</source>
        <translation>--csv-window %1: a START nem lehet a STOP után</translation>
    </message>
    <message>
        <source>--csv-window %1 holds no cycle of the run (t = 0 to %2 s)</source>
        <translation>a --csv-window %1 a futás egyetlen ciklusát sem tartalmazza (t = 0 és %2 s között)</translation>
    </message>
    <message>
        <source>--jobs must be an integer from 1 to 256, got &apos;%1&apos;</source>
        <translation>a --jobs 1 és 256 közötti egész szám legyen, a megadott érték &apos;%1&apos;</translation>
    </message>
    <message>
        <source>With --sweep: run only the K-th of N interleaved slices of the combinations (K from 0 to N-1) and write DIR/sweep.part-K-of-N.csv; --merge-sweep joins the parts.</source>
        <translation>A --sweep mellett: a kombinációk N fésűsen elosztott szeletéből csak a K-adik futtatása (K 0-tól N-1-ig), kiírás a DIR/sweep.part-K-of-N.csv fájlba; a --merge-sweep egyesíti a részeket.</translation>
    </message>
    <message>
        <source>Join the parts sweep.part-K-of-N.csv found in DIR (and in any further directories given as arguments) into --out DIR: sweep.csv, as the unsharded sweep writes it, and its figures.</source>
        <translation>A DIR könyvtárban (és az argumentumként megadott további könyvtárakban) talált sweep.part-K-of-N.csv részek egyesítése a --out DIR könyvtárba: sweep.csv, ahogy a fel nem osztott pásztázás írná, és az ábrái.</translation>
    </message>
    <message>
        <source>--merge-sweep joins the parts&apos; own sweep: give it no --%1</source>
        <translation>a --merge-sweep a részek saját pásztázását egyesíti: mellé nem adható meg --%1</translation>
    </message>
    <message>
        <source>--shard needs --sweep</source>
        <translation>a --shard csak a --sweep mellett adható meg</translation>
    </message>
    <message>
        <source>--shard must be K/N with N &gt;= 1 and 0 &lt;= K &lt; N (K counts from 0), got &apos;%1&apos;</source>
        <translation>a --shard K/N alakú legyen, N &gt;= 1 és 0 &lt;= K &lt; N (K 0-tól számol), a megadott érték &apos;%1&apos;</translation>
    </message>
    <message>
        <source>--sweep gives %1 combinations; add --yes to run more than 10000</source>
        <translation>a --sweep %1 kombinációt ad; 10000-nél többhöz add meg a --yes kapcsolót</translation>
    </message>
    <message>
        <source>--sweep gives %1 combinations; at most 10000000 are supported</source>
        <translation>a --sweep %1 kombinációt ad; legfeljebb 10000000 támogatott</translation>
    </message>
    <message>
        <source>trajectory.csv would be about %1 (%2 rows)</source>
        <translation>a trajectory.csv kb. %1 lenne (%2 sor)</translation>
    </message>
    <message>
        <source>the %1 trajectory.csv files would be about %2 (%3 rows in all)</source>
        <translation>a(z) %1 trajectory.csv fájl együtt kb. %2 lenne (összesen %3 sor)</translation>
    </message>
    <message>
        <source>--csv-stride N (every N-th cycle) or --csv-window START:STOP (only the rows with START &lt;= t &lt;= STOP)</source>
        <translation>--csv-stride N (minden N-edik ciklus) vagy --csv-window START:STOP (csak a START &lt;= t &lt;= STOP sorok)</translation>
    </message>
    <message>
        <source>%1, more than the %2 free on the file system of &apos;%3&apos;; write fewer rows with %4, or leave csv out of --formats</source>
        <translation>%1, több, mint a(z) &apos;%3&apos; fájlrendszerén szabad %2; írj kevesebb sort ezzel: %4, vagy hagyd ki a csv-t a --formats listából</translation>
    </message>
    <message>
        <source>%1; above %2 write fewer rows with %3, leave csv out of --formats, or add --yes</source>
        <translation>%1; %2 fölött írj kevesebb sort ezzel: %3, hagyd ki a csv-t a --formats listából, vagy add meg a --yes kapcsolót</translation>
    </message>
    <message>
        <source>--merge-sweep: &apos;%1&apos; is not a directory</source>
        <translation>--merge-sweep: a(z) &apos;%1&apos; nem könyvtár</translation>
    </message>
    <message>
        <source>--merge-sweep: cannot list &apos;%1&apos;: %2</source>
        <translation>--merge-sweep: a(z) &apos;%1&apos; tartalma nem listázható: %2</translation>
    </message>
    <message>
        <source>cannot read &apos;%1&apos;</source>
        <translation>a(z) &apos;%1&apos; nem olvasható</translation>
    </message>
    <message>
        <source>%1 holds %2, not the part its name says</source>
        <translation>a(z) %1 a(z) %2 részt tartalmazza, nem azt, amit a neve mond</translation>
    </message>
    <message>
        <source>--merge-sweep: no sweep.part-K-of-N.csv in %1</source>
        <translation>--merge-sweep: nincs sweep.part-K-of-N.csv itt: %1</translation>
    </message>
    <message>
        <source>Threads of --sweep, and for the variants of a --tune point (default: the number of cores).</source>
        <translation>A --sweep szálainak száma, és egy --tune pont változatainak szálai (alapértelmezés: a processzormagok száma).</translation>
    </message>
    <message>
        <source>Run several controllers on the same noise and events: adaptive and non-adaptive, or the list given after it, e.g. --compare nonadaptive,abstract-rotation,rfpt (choices: %1). With --headless one subdirectory each, overlays and ratios; in the window, the controllers overlaid.</source>
        <translation>Több szabályozó futtatása azonos zajjal és eseményekkel: adaptív és nem adaptív, vagy az utána megadott lista, pl. --compare nonadaptive,abstract-rotation,rfpt (választható: %1). A --headless mellett mindegyiknek saját alkönyvtár, egymásra rajzolt ábrák és arányok; az ablakban a szabályozók egymásra rajzolva.</translation>
    </message>
</context>
<context>
    <name>fpi::app::CoreMessages</name>
    <message>
        <source>unknown preset &apos;%1&apos; (valid presets: %2)</source>
        <translation>ismeretlen előbeállítás: &apos;%1&apos; (érvényesek: %2)</translation>
    </message>
    <message>
        <source>--compare: unknown controller &apos;%1&apos; (valid: %2)</source>
        <translation>--compare: ismeretlen szabályozó: &apos;%1&apos; (érvényesek: %2)</translation>
    </message>
    <message>
        <source>--compare names &apos;%1&apos; twice</source>
        <translation>a --compare kétszer nevezi meg ezt: &apos;%1&apos;</translation>
    </message>
    <message>
        <source>--set expects KEY=VALUE with a non-empty KEY, got &apos;%1&apos;</source>
        <translation>a --set KULCS=ÉRTÉK alakot vár, nem üres KULCCSAL, a megadott érték &apos;%1&apos;</translation>
    </message>
    <message>
        <source>--set expects KEY=VALUE, got &apos;%1&apos;</source>
        <translation>a --set KULCS=ÉRTÉK alakot vár, a megadott érték &apos;%1&apos;</translation>
    </message>
    <message>
        <source>--sweep expects KEY=START:STOP:STEP or KEY=V1,V2,..., got &apos;%1&apos;</source>
        <translation>a --sweep KULCS=START:STOP:STEP vagy KULCS=É1,É2,... alakot vár, a megadott érték &apos;%1&apos;</translation>
    </message>
    <message>
        <source>the range %1 is empty</source>
        <translation>a(z) %1 tartomány üres</translation>
    </message>
    <message>
        <source>the range %1 has more than 1000000 values</source>
        <translation>a(z) %1 tartomány 1000000-nál több értéket ad</translation>
    </message>
    <message>
        <source>STEP must not be 0</source>
        <translation>a STEP nem lehet 0</translation>
    </message>
    <message>
        <source>a range is START:STOP:STEP, got &apos;%1&apos;</source>
        <translation>a tartomány alakja START:STOP:STEP, a megadott érték &apos;%1&apos;</translation>
    </message>
    <message>
        <source>START must be a finite number, got &apos;%1&apos;</source>
        <translation>a START véges szám legyen, a megadott érték &apos;%1&apos;</translation>
    </message>
    <message>
        <source>STOP must be a finite number, got &apos;%1&apos;</source>
        <translation>a STOP véges szám legyen, a megadott érték &apos;%1&apos;</translation>
    </message>
    <message>
        <source>STEP must be a finite number, got &apos;%1&apos;</source>
        <translation>a STEP véges szám legyen, a megadott érték &apos;%1&apos;</translation>
    </message>
    <message>
        <source>no values given</source>
        <translation>nincs megadva érték</translation>
    </message>
    <message>
        <source>empty value in &apos;%1&apos;</source>
        <translation>üres érték ebben: &apos;%1&apos;</translation>
    </message>
    <message>
        <source>unknown key &apos;%1&apos; (valid keys in %2: %3)</source>
        <translation>ismeretlen kulcs: &apos;%1&apos; (a(z) %2 érvényes kulcsai: %3)</translation>
    </message>
    <message>
        <source>unknown key &apos;%1&apos; (valid keys: %2)</source>
        <translation>ismeretlen kulcs: &apos;%1&apos; (érvényes kulcsok: %2)</translation>
    </message>
    <message>
        <source>cannot read scenario file &apos;%1&apos;: it is a directory</source>
        <translation>a(z) &apos;%1&apos; forgatókönyvfájl nem olvasható: könyvtár</translation>
    </message>
    <message>
        <source>cannot read scenario file &apos;%1&apos; (is it a directory?)</source>
        <translation>a(z) &apos;%1&apos; forgatókönyvfájl nem olvasható (könyvtár?)</translation>
    </message>
    <message>
        <source>cannot read scenario file &apos;%1&apos;</source>
        <translation>a(z) &apos;%1&apos; forgatókönyvfájl nem olvasható</translation>
    </message>
    <message>
        <source>%1 is not a parameter of %2 (its parameters: %3)</source>
        <translation>a(z) %1 nem paramétere ennek: %2 (paraméterei: %3)</translation>
    </message>
    <message>
        <source>--sweep combination %1: %2</source>
        <translation>--sweep, a(z) %1 kombináció: %2</translation>
    </message>
    <message>
        <source>--sweep %1: %2</source>
        <translation>--sweep %1: %2</translation>
    </message>
    <message>
        <source>--set %1: %2</source>
        <translation>--set %1: %2</translation>
    </message>
    <message>
        <source>%1 must be %2, got %3</source>
        <translation>a(z) %1 értéke %2 legyen, a megadott érték %3</translation>
    </message>
    <message>
        <source>an integer &gt;= %1</source>
        <translation>egész szám, &gt;= %1</translation>
    </message>
    <message>
        <source>an integer &lt;= %1</source>
        <translation>egész szám, &lt;= %1</translation>
    </message>
    <message>
        <source>an integer from %1 to %2</source>
        <translation>egész szám %1 és %2 között</translation>
    </message>
    <message>
        <source>one of %1</source>
        <translation>ezek egyike: %1</translation>
    </message>
    <message>
        <source>true or false</source>
        <translation>true vagy false</translation>
    </message>
    <message>
        <source>a list (a JSON array)</source>
        <translation>lista (JSON-tömb)</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>objektum</translation>
    </message>
    <message>
        <source>--over expects KEY=START:STOP:STEP or KEY=V1,V2,..., got &apos;%1&apos;</source>
        <translation>a --over KULCS=START:STOP:STEP vagy KULCS=É1,É2,... alakot vár, a megadott érték &apos;%1&apos;</translation>
    </message>
    <message>
        <source>--tune expects KEY=LO:HI, got &apos;%1&apos;</source>
        <translation>a --tune KULCS=LO:HI alakot vár, a megadott érték &apos;%1&apos;</translation>
    </message>
    <message>
        <source>a box is LO:HI, got &apos;%1&apos;</source>
        <translation>a tartomány alakja LO:HI, a megadott érték &apos;%1&apos;</translation>
    </message>
    <message>
        <source>LO must be a finite number, got &apos;%1&apos;</source>
        <translation>a LO véges szám legyen, a megadott érték &apos;%1&apos;</translation>
    </message>
    <message>
        <source>HI must be a finite number, got &apos;%1&apos;</source>
        <translation>a HI véges szám legyen, a megadott érték &apos;%1&apos;</translation>
    </message>
    <message>
        <source>LO must be less than HI, got %1</source>
        <translation>a LO kisebb legyen a HI-nál, a megadott érték %1</translation>
    </message>
    <message>
        <source>%1 is not a number: it cannot be tuned</source>
        <translation>a(z) %1 nem szám: nem hangolható</translation>
    </message>
    <message>
        <source>the seed chooses the noise: it cannot be tuned (vary it with --over)</source>
        <translation>a seed a zajt választja ki: nem hangolható (a --over változtathatja)</translation>
    </message>
    <message>
        <source>the box %1 holds 0, which %2 must not be</source>
        <translation>a(z) %1 tartomány tartalmazza a 0-t, a(z) %2 értéke pedig nem lehet 0</translation>
    </message>
    <message>
        <source>given twice: give one box per key</source>
        <translation>kétszer szerepel: kulcsonként egy tartományt adjon meg</translation>
    </message>
    <message>
        <source>also varied by --over: a key is tuned or varied, not both</source>
        <translation>a --over is változtatja: egy kulcs vagy hangolható, vagy változtatható, a kettő együtt nem</translation>
    </message>
    <message>
        <source>at most %1 keys can be tuned at once, got %2</source>
        <translation>egyszerre legfeljebb %1 kulcs hangolható, a megadott szám %2</translation>
    </message>
    <message>
        <source>--over gives %1 variants; at most %2 are supported</source>
        <translation>a --over %1 változatot ad; legfeljebb %2 támogatott</translation>
    </message>
    <message>
        <source>--objective: unknown metric &apos;%1&apos; (valid: %2)</source>
        <translation>--objective: ismeretlen mérőszám: &apos;%1&apos; (érvényesek: %2)</translation>
    </message>
    <message>
        <source>--robust must be worst or mean, got &apos;%1&apos;</source>
        <translation>a --robust értéke worst vagy mean legyen, a megadott érték &apos;%1&apos;</translation>
    </message>
    <message>
        <source>--over combination %1: %2</source>
        <translation>--over, a(z) %1 kombináció: %2</translation>
    </message>
    <message>
        <source>--tune corner %1, --over %2: %3</source>
        <translation>--tune, a(z) %1 sarokpont, --over %2: %3</translation>
    </message>
    <message>
        <source>--tune corner %1: %2</source>
        <translation>--tune, a(z) %1 sarokpont: %2</translation>
    </message>
    <message>
        <source>--over %1: %2</source>
        <translation>--over %1: %2</translation>
    </message>
    <message>
        <source>--tune %1: %2</source>
        <translation>--tune %1: %2</translation>
    </message>
</context>
<context>
    <name>fpi::app::PaperReport</name>
    <message>
        <source>FPI Lab — reproduction of the seed paper</source>
        <translation>FPI Lab — a kiinduló cikk reprodukciója</translation>
    </message>
    <message>
        <source>Reproduction of the seed paper&apos;s simulations</source>
        <translation>A kiinduló cikk szimulációinak reprodukciója</translation>
    </message>
    <message>
        <source>Metrics of every preset</source>
        <translation>Minden előbeállítás mérőszámai</translation>
    </message>
    <message>
        <source>preset</source>
        <translation>előbeállítás</translation>
    </message>
    <message>
        <source>seed figures</source>
        <translation>a cikk ábrái</translation>
    </message>
    <message>
        <source>controller</source>
        <translation>szabályozó</translation>
    </message>
    <message>
        <source>noise</source>
        <translation>zaj</translation>
    </message>
    <message>
        <source>status</source>
        <translation>állapot</translation>
    </message>
    <message>
        <source>rms error (m)</source>
        <translation>rms hiba (m)</translation>
    </message>
    <message>
        <source>control effort (N²s)</source>
        <translation>beavatkozási energia (N²s)</translation>
    </message>
    <message>
        <source>The paper&apos;s claims and what these runs show</source>
        <translation>A cikk állításai és amit ezek a futások mutatnak</translation>
    </message>
    <message>
        <source>the paper says</source>
        <translation>a cikk szerint</translation>
    </message>
    <message>
        <source>these runs show</source>
        <translation>ezek a futások szerint</translation>
    </message>
    <message>
        <source>agrees?</source>
        <translation>egyezik?</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>igen</translation>
    </message>
    <message>
        <source>partly</source>
        <translation>részben</translation>
    </message>
    <message>
        <source>no</source>
        <translation>nem</translation>
    </message>
    <message>
        <source>Why some presets diverge: the stability map of L × λa</source>
        <translation>Miért divergál néhány előbeállítás: az L × λa stabilitási térkép</translation>
    </message>
    <message>
        <source>Figures 2–22 of the paper, rebuilt</source>
        <translation>A cikk 2–22. ábrái újraszámolva</translation>
    </message>
    <message>
        <source>Figure %1</source>
        <translation>%1. ábra</translation>
    </message>
    <message>
        <source>Beyond the paper</source>
        <translation>A cikken túl</translation>
    </message>
    <message>
        <source>what it shows</source>
        <translation>mit mutat</translation>
    </message>
    <message>
        <source>adaptive</source>
        <translation>adaptív</translation>
    </message>
    <message>
        <source>non-adaptive twin</source>
        <translation>nem adaptív iker</translation>
    </message>
    <message>
        <source>rms error ratio</source>
        <translation>rms hibaarány</translation>
    </message>
    <message>
        <source>as expected?</source>
        <translation>a várt módon?</translation>
    </message>
    <message>
        <source>ok</source>
        <translation>rendben</translation>
    </message>
    <message>
        <source>diverged at t = %1 s</source>
        <translation>divergált: t = %1 s</translation>
    </message>
    <message>
        <source>This run diverged at t = %1 s (%2).</source>
        <translation>Ez a futás divergált: t = %1 s (%2).</translation>
    </message>
    <message>
        <source>rms error %1</source>
        <translation>rms hiba: %1</translation>
    </message>
    <message>
        <source>diverged at t = %1 s (%2)</source>
        <translation>divergált: t = %1 s (%2)</translation>
    </message>
</context>
<context>
    <name>fpi::keys</name>
    <message>
        <source>Duration T</source>
        <extracomment>label of duration_s</extracomment>
        <translation>Időtartam T</translation>
    </message>
    <message>
        <source>Simulated time; the run has N = round(T/δt) control cycles and the time axes span it.</source>
        <extracomment>help of duration_s</extracomment>
        <translation>Szimulált idő; a futás N = round(T/δt) szabályozási ciklusból áll, és az időtengelyek ezt fogják át.</translation>
    </message>
    <message>
        <source>s</source>
        <extracomment>unit</extracomment>
        <translation>s</translation>
    </message>
    <message>
        <source>Cycle time δt</source>
        <extracomment>label of cycle_time_s</extracomment>
        <translation>Ciklusidő δt</translation>
    </message>
    <message>
        <source>The controller measures and sets u once per cycle (and must not exceed T). The accelerations are estimated by dividing by δt², so a finer δt amplifies measurement noise into the control force; the paper finds δt = 10 ms far calmer than 1 ms with noise.</source>
        <extracomment>help of cycle_time_s</extracomment>
        <translation>A szabályozó ciklusonként egyszer mér és állítja be u-t (δt nem lehet nagyobb T-nél). A gyorsulásokat δt²-tel osztva becsli, ezért finomabb δt a mérési zajt felerősítve viszi át a vezérlő erőre; a cikk szerint zajjal δt = 10 ms sokkal nyugodtabb, mint 1 ms.</translation>
    </message>
    <message>
        <source>Buffer length L</source>
        <extracomment>label of buffer_length</extracomment>
        <translation>Pufferhossz L</translation>
    </message>
    <message>
        <source>How many of the latest measured positions the quadratic least-squares filter fits and the deformation works on. A longer buffer smooths noise better but lags behind the motion: the paper finds L = 5 good and L = 25 too long. L = 3 means no smoothing.</source>
        <extracomment>help of buffer_length</extracomment>
        <translation>Hány legutóbb mért pozícióra illeszt a másodfokú legkisebb négyzetes szűrő, és hányon dolgozik a deformáció. Hosszabb puffer jobban simítja a zajt, de késik a mozgáshoz képest: a cikk szerint L = 5 jó, L = 25 túl hosszú. L = 3 simítás nélküli.</translation>
    </message>
    <message>
        <source>samples</source>
        <extracomment>unit</extracomment>
        <translation>minta</translation>
    </message>
    <message>
        <source>Noise amplitude</source>
        <extracomment>label of noise_amplitude</extracomment>
        <translation>Zajamplitúdó</translation>
    </message>
    <message>
        <source>The controller sees q̃ = q + A_noise·2(0.5 − r), r uniform in [0, 1): uniform noise in ±A_noise (in the unit of q). The paper uses 0.02. More noise makes the estimated accelerations and the control force fluctuate.</source>
        <extracomment>help of noise_amplitude</extracomment>
        <translation>A szabályozó q̃ = q + A_noise·2(0.5 − r) értéket lát, r egyenletes eloszlású [0, 1)-ben: egyenletes zaj ±A_noise között (q mértékegységében). A cikk 0.02-t használ. Több zaj mellett a becsült gyorsulások és a vezérlő erő ingadoznak.</translation>
    </message>
    <message>
        <source>m</source>
        <extracomment>unit</extracomment>
        <translation>m</translation>
    </message>
    <message>
        <source>Seed</source>
        <extracomment>label of seed</extracomment>
        <translation>Mag (seed)</translation>
    </message>
    <message>
        <source>Metrics from</source>
        <extracomment>label of metrics_from_s</extracomment>
        <translation>Mérőszámok ettől</translation>
    </message>
    <message>
        <source>The metrics (rms error, IAE, control effort, …) count only the cycles with t ≥ this time, e.g. to leave out the initial transient.</source>
        <extracomment>help of metrics_from_s</extracomment>
        <translation>A mérőszámok (rms hiba, IAE, beavatkozási energia, …) csak a t ≥ ezen időpont ciklusokat veszik figyelembe, pl. a kezdeti tranziens kihagyására.</translation>
    </message>
    <message>
        <source>Adaptive</source>
        <extracomment>label of controller.adaptive</extracomment>
        <translation>Adaptív</translation>
    </message>
    <message>
        <source>true: the deformation adapts the demand to the plant; false: the approximate model gets q̈ᴰᵉˢ unchanged (the non-adaptive twin).</source>
        <extracomment>help of controller.adaptive</extracomment>
        <translation>true: a deformáció a szakaszhoz igazítja az előírt értéket; false: a közelítő modell változatlanul kapja a q̈ᴰᵉˢ-t (a nem adaptív iker).</translation>
    </message>
    <message>
        <source>Kinematic block</source>
        <extracomment>label of controller.kinematic</extracomment>
        <translation>Kinematikai blokk</translation>
    </message>
    <message>
        <source>PID: q̈ᴰᵉˢ = q̈ᴺ + 3Λė + 3Λ²e + Λ³∫e (with the error integral, removes steady errors). PD: q̈ᴰᵉˢ = q̈ᴺ + 2Λė + Λ²e.</source>
        <extracomment>help of controller.kinematic</extracomment>
        <translation>PID: q̈ᴰᵉˢ = q̈ᴺ + 3Λė + 3Λ²e + Λ³∫e (a hibaintegrállal megszünteti a maradó hibát). PD: q̈ᴰᵉˢ = q̈ᴺ + 2Λė + Λ²e.</translation>
    </message>
    <message>
        <source>PID</source>
        <extracomment>a choice of controller.kinematic</extracomment>
        <translation>PID</translation>
    </message>
    <message>
        <source>PD</source>
        <extracomment>a choice of controller.kinematic</extracomment>
        <translation>PD</translation>
    </message>
    <message>
        <source>Λ</source>
        <extracomment>label of controller.Lambda_per_s</extracomment>
        <translation>Λ</translation>
    </message>
    <message>
        <source>Pole of the kinematic block: the tracking error is prescribed to decay like (d/dt + Λ)³∫e = 0 (PID) or (d/dt + Λ)²e = 0 (PD). Larger Λ corrects errors faster but asks for larger accelerations and forces.</source>
        <extracomment>help of controller.Lambda_per_s</extracomment>
        <translation>A kinematikai blokk pólusa: a követési hiba előírt lecsengése (d/dt + Λ)³∫e = 0 (PID) vagy (d/dt + Λ)²e = 0 (PD). Nagyobb Λ gyorsabban javítja a hibát, de nagyobb gyorsulásokat és erőket igényel.</translation>
    </message>
    <message>
        <source>1/s</source>
        <extracomment>unit</extracomment>
        <translation>1/s</translation>
    </message>
    <message>
        <source>R</source>
        <extracomment>label of controller.R</extracomment>
        <translation>R</translation>
    </message>
    <message>
        <source>The buffers are lifted onto a sphere of radius R in one more dimension, where the abstract rotation works. Larger R makes each rotation smaller and the adaptation gentler; R must exceed the norm of every buffer, or the run stops with &quot;buffer norm ≥ R&quot;. Unused by RFPT.</source>
        <extracomment>help of controller.R</extracomment>
        <translation>A pufferek egy dimenzióval magasabb térben egy R sugarú gömbre kerülnek, ott dolgozik az absztrakt forgatás. Nagyobb R mellett minden forgatás kisebb, az adaptáció szelídebb; R-nek minden puffer normájánál nagyobbnak kell lennie, különben a futás „puffernorma ≥ R” üzenettel leáll. Az RFPT nem használja.</translation>
    </message>
    <message>
        <source>λₐ</source>
        <extracomment>label of controller.lambda_a</extracomment>
        <translation>λₐ</translation>
    </message>
    <message>
        <source>Fraction of the angle between the observed and the desired buffer that each cycle&apos;s rotation applies. 0 switches the adaptation off; 1 rotates fully. Smaller values converge more slowly but more calmly; the paper uses 0.9. Unused by RFPT.</source>
        <extracomment>help of controller.lambda_a</extracomment>
        <translation>A megfigyelt és a kívánt puffer közötti szögnek az a hányada, amellyel az egyes ciklusok forgatása elfordít. 0 kikapcsolja az adaptációt; 1 teljesen elforgat. Kisebb értékek lassabban, de nyugodtabban konvergálnak; a cikk 0.9-et használ. Az RFPT nem használja.</translation>
    </message>
    <message>
        <source>Deformation</source>
        <extracomment>label of controller.deformation</extracomment>
        <translation>Deformáció</translation>
    </message>
    <message>
        <source>abstract-rotation</source>
        <extracomment>a choice of controller.deformation</extracomment>
        <translation>absztrakt forgatás</translation>
    </message>
    <message>
        <source>rfpt</source>
        <extracomment>a choice of controller.deformation</extracomment>
        <translation>RFPT</translation>
    </message>
    <message>
        <source>RFPT K</source>
        <extracomment>label of controller.rfpt.K</extracomment>
        <translation>RFPT K</translation>
    </message>
    <message>
        <source>The shift of the fixed point transformation: it needs |K| far above |q̈ᴰᵉᶠ|; with noise a larger K (and a smaller A) keeps the iteration contracting.</source>
        <extracomment>help of controller.rfpt.K</extracomment>
        <translation>A fixpont-transzformáció eltolása: |K| legyen sokkal nagyobb |q̈ᴰᵉᶠ|-nél; zajjal nagyobb K (és kisebb A) tartja kontraktívnak az iterációt.</translation>
    </message>
    <message>
        <source>m/s²</source>
        <extracomment>unit</extracomment>
        <translation>m/s²</translation>
    </message>
    <message>
        <source>RFPT B</source>
        <extracomment>label of controller.rfpt.B</extracomment>
        <translation>RFPT B</translation>
    </message>
    <message>
        <source>The sign and size (−1 … 1, not 0) of the correction per cycle; it must have the sign that makes the iteration contract.</source>
        <extracomment>help of controller.rfpt.B</extracomment>
        <translation>A ciklusonkénti korrekció előjele és nagysága (−1 … 1, nem 0); olyan előjelűnek kell lennie, amely mellett az iteráció kontraktív.</translation>
    </message>
    <message>
        <source>RFPT A</source>
        <extracomment>label of controller.rfpt.A</extracomment>
        <translation>RFPT A</translation>
    </message>
    <message>
        <source>Scales the acceleration error inside the sigmoid: each cycle adds about A·K·|B| times (q̈ᴰᵉˢ − q̈ᴼᵇˢ) to q̈ᴰᵉᶠ.</source>
        <extracomment>help of controller.rfpt.A</extracomment>
        <translation>A gyorsulási hibát skálázza a szigmoidon belül: minden ciklus nagyjából A·K·|B|-szer (q̈ᴰᵉˢ − q̈ᴼᵇˢ)-t ad q̈ᴰᵉᶠ-hez.</translation>
    </message>
    <message>
        <source>s²/m</source>
        <extracomment>unit</extracomment>
        <translation>s²/m</translation>
    </message>
    <message>
        <source>RFPT sigmoid</source>
        <extracomment>label of controller.rfpt.sigmoid</extracomment>
        <translation>RFPT szigmoid</translation>
    </message>
    <message>
        <source>tanh, or the algebraic σ(x) = x/(1 + |x|).</source>
        <extracomment>help of controller.rfpt.sigmoid</extracomment>
        <translation>tanh, vagy az algebrai σ(x) = x/(1 + |x|).</translation>
    </message>
    <message>
        <source>tanh</source>
        <extracomment>a choice of controller.rfpt.sigmoid</extracomment>
        <translation>tanh</translation>
    </message>
    <message>
        <source>algebraic</source>
        <extracomment>a choice of controller.rfpt.sigmoid</extracomment>
        <translation>algebrai</translation>
    </message>
    <message>
        <source>Plant kind</source>
        <extracomment>label of plant.kind</extracomment>
        <translation>Szakasz fajtája</translation>
    </message>
    <message>
        <source>The system really controlled: m·q̈ = −g(q(t−τ), q̇(t−τ)) + u + d. Choosing a kind gives its parameters their defaults; the model follows while it has the plant&apos;s kind.</source>
        <extracomment>help of plant.kind</extracomment>
        <translation>A ténylegesen szabályozott rendszer: m·q̈ = −g(q(t−τ), q̇(t−τ)) + u + d. Egy fajta kiválasztása a paramétereit alapértékre állítja; a modell követi, amíg a szakasz fajtája az övé is.</translation>
    </message>
    <message>
        <source>van-der-pol</source>
        <extracomment>a choice of plant.kind</extracomment>
        <translation>van der Pol</translation>
    </message>
    <message>
        <source>duffing</source>
        <extracomment>a choice of plant.kind</extracomment>
        <translation>Duffing</translation>
    </message>
    <message>
        <source>pendulum</source>
        <extracomment>a choice of plant.kind</extracomment>
        <translation>inga</translation>
    </message>
    <message>
        <source>mass-spring-damper</source>
        <extracomment>a choice of plant.kind</extracomment>
        <translation>tömeg–rugó–csillapító</translation>
    </message>
    <message>
        <source>Stiffness k</source>
        <extracomment>label of plant.k</extracomment>
        <translation>Merevség k</translation>
    </message>
    <message>
        <source>Restoring force −k·q(t−τ). Larger k makes the free oscillation faster. The controller does not know this value; it uses the model&apos;s.</source>
        <extracomment>help of plant.k</extracomment>
        <translation>Visszatérítő erő: −k·q(t−τ). Nagyobb k gyorsabb szabad lengést ad. A szabályozó nem ismeri ezt az értéket; a modellét használja.</translation>
    </message>
    <message>
        <source>N/m</source>
        <extracomment>unit</extracomment>
        <translation>N/m</translation>
    </message>
    <message>
        <source>Inertia m</source>
        <extracomment>label of plant.m</extracomment>
        <translation>Tehetetlenség m</translation>
    </message>
    <message>
        <source>Divides the sum of the forces: m·q̈ = −g + u + d. A larger m responds more slowly to u; the adaptive iteration contracts only while the model&apos;s m̂ is not far above it. The controller does not know this value; it uses the model&apos;s.</source>
        <extracomment>help of plant.m</extracomment>
        <translation>Az erők összegét osztja: m·q̈ = −g + u + d. Nagyobb m lassabban reagál u-ra; az adaptív iteráció csak addig kontraktív, amíg a modell m̂ értéke nem sokkal nagyobb nála. A szabályozó nem ismeri ezt az értéket; a modellét használja.</translation>
    </message>
    <message>
        <source>kg</source>
        <extracomment>unit</extracomment>
        <translation>kg</translation>
    </message>
    <message>
        <source>Delay τ</source>
        <extracomment>label of plant.tau_s</extracomment>
        <translation>Késleltetés τ</translation>
    </message>
    <message>
        <source>The restoring force acts on the state of τ seconds ago. A longer delay makes the system harder to control. The controller does not know this value; it uses the model&apos;s.</source>
        <extracomment>help of plant.tau_s</extracomment>
        <translation>A visszatérítő erő a τ másodperccel korábbi állapotra hat. Hosszabb késleltetés mellett a rendszer nehezebben szabályozható. A szabályozó nem ismeri ezt az értéket; a modellét használja.</translation>
    </message>
    <message>
        <source>Separator a</source>
        <extracomment>label of plant.a</extracomment>
        <translation>Elválasztó a</translation>
    </message>
    <message>
        <source>Where the van der Pol term changes sign: it pumps energy in for |q| &lt; a and damps for |q| &gt; a. The controller does not know this value; it uses the model&apos;s.</source>
        <extracomment>help of plant.a</extracomment>
        <translation>Ahol a van der Pol-tag előjelet vált: |q| &lt; a esetén energiát táplál be, |q| &gt; a esetén csillapít. A szabályozó nem ismeri ezt az értéket; a modellét használja.</translation>
    </message>
    <message>
        <source>Excitation b₁</source>
        <extracomment>label of plant.b1</extracomment>
        <translation>Gerjesztés b₁</translation>
    </message>
    <message>
        <source>Strength of the van der Pol term b₁(a² − q²)q̇; larger b₁ means a stronger self-excited oscillation. The controller does not know this value; it uses the model&apos;s.</source>
        <extracomment>help of plant.b1</extracomment>
        <translation>A b₁(a² − q²)q̇ van der Pol-tag erőssége; nagyobb b₁ erősebb öngerjesztett lengést jelent. A szabályozó nem ismeri ezt az értéket; a modellét használja.</translation>
    </message>
    <message>
        <source>N·s/m</source>
        <extracomment>unit</extracomment>
        <translation>N·s/m</translation>
    </message>
    <message>
        <source>Damping b₂</source>
        <extracomment>label of plant.b2</extracomment>
        <translation>Csillapítás b₂</translation>
    </message>
    <message>
        <source>Ordinary viscous damping −b₂·q̇. The controller does not know this value; it uses the model&apos;s.</source>
        <extracomment>help of plant.b2</extracomment>
        <translation>Közönséges viszkózus csillapítás: −b₂·q̇. A szabályozó nem ismeri ezt az értéket; a modellét használja.</translation>
    </message>
    <message>
        <source>Linear stiffness k</source>
        <extracomment>label of plant.k</extracomment>
        <translation>Lineáris merevség k</translation>
    </message>
    <message>
        <source>The linear part k·q of the spring. The controller does not know this value; it uses the model&apos;s.</source>
        <extracomment>help of plant.k</extracomment>
        <translation>A rugó lineáris része, k·q. A szabályozó nem ismeri ezt az értéket; a modellét használja.</translation>
    </message>
    <message>
        <source>Cubic stiffness k₃</source>
        <extracomment>label of plant.k3</extracomment>
        <translation>Köbös merevség k₃</translation>
    </message>
    <message>
        <source>The cubic part k₃·q³ of the spring: the spring hardens for k₃ &gt; 0 and softens for k₃ &lt; 0. The controller does not know this value; it uses the model&apos;s.</source>
        <extracomment>help of plant.k3</extracomment>
        <translation>A rugó köbös része, k₃·q³: k₃ &gt; 0 esetén a rugó keményedő, k₃ &lt; 0 esetén lágyuló. A szabályozó nem ismeri ezt az értéket; a modellét használja.</translation>
    </message>
    <message>
        <source>N/m³</source>
        <extracomment>unit</extracomment>
        <translation>N/m³</translation>
    </message>
    <message>
        <source>Damping b</source>
        <extracomment>label of plant.b</extracomment>
        <translation>Csillapítás b</translation>
    </message>
    <message>
        <source>Viscous damping b·q̇. The controller does not know this value; it uses the model&apos;s.</source>
        <extracomment>help of plant.b</extracomment>
        <translation>Viszkózus csillapítás: b·q̇. A szabályozó nem ismeri ezt az értéket; a modellét használja.</translation>
    </message>
    <message>
        <source>Gravity torque G</source>
        <extracomment>label of plant.G</extracomment>
        <translation>Gravitációs nyomaték G</translation>
    </message>
    <message>
        <source>G = m·g·l, the largest torque gravity exerts on the pendulum (at q = ±π/2). The controller does not know this value; it uses the model&apos;s.</source>
        <extracomment>help of plant.G</extracomment>
        <translation>G = m·g·l, a legnagyobb nyomaték, amelyet a gravitáció az ingára kifejt (q = ±π/2-nél). A szabályozó nem ismeri ezt az értéket; a modellét használja.</translation>
    </message>
    <message>
        <source>N·m</source>
        <extracomment>unit</extracomment>
        <translation>N·m</translation>
    </message>
    <message>
        <source>Viscous friction b·q̇ in the pivot. The controller does not know this value; it uses the model&apos;s.</source>
        <extracomment>help of plant.b</extracomment>
        <translation>Viszkózus súrlódás a csuklóban: b·q̇. A szabályozó nem ismeri ezt az értéket; a modellét használja.</translation>
    </message>
    <message>
        <source>N·m·s</source>
        <extracomment>unit</extracomment>
        <translation>N·m·s</translation>
    </message>
    <message>
        <source>The spring&apos;s restoring force k·q. The controller does not know this value; it uses the model&apos;s.</source>
        <extracomment>help of plant.k</extracomment>
        <translation>A rugó visszatérítő ereje, k·q. A szabályozó nem ismeri ezt az értéket; a modellét használja.</translation>
    </message>
    <message>
        <source>Initial position</source>
        <extracomment>label of plant.q0</extracomment>
        <translation>Kezdeti pozíció</translation>
    </message>
    <message>
        <source>The plant&apos;s position at t = 0 (and its history before).</source>
        <extracomment>help of plant.q0</extracomment>
        <translation>A szakasz pozíciója t = 0-ban (és az azt megelőző előzmény).</translation>
    </message>
    <message>
        <source>Initial velocity</source>
        <extracomment>label of plant.qdot0</extracomment>
        <translation>Kezdeti sebesség</translation>
    </message>
    <message>
        <source>The plant&apos;s velocity at t = 0 (and its history before).</source>
        <extracomment>help of plant.qdot0</extracomment>
        <translation>A szakasz sebessége t = 0-ban (és az azt megelőző előzmény).</translation>
    </message>
    <message>
        <source>m/s</source>
        <extracomment>unit</extracomment>
        <translation>m/s</translation>
    </message>
    <message>
        <source>Integrator</source>
        <extracomment>label of plant.integrator</extracomment>
        <translation>Integrátor</translation>
    </message>
    <message>
        <source>Semi-implicit Euler (default) updates q̇ first and q with the new q̇; explicit Euler uses the old q̇. Both hold u constant over a cycle.</source>
        <extracomment>help of plant.integrator</extracomment>
        <translation>A félimplicit Euler-módszer (alapértelmezés) először q̇-t frissíti, majd q-t az új q̇-vel; az explicit Euler a régi q̇-t használja. Mindkettő egy cikluson át állandónak tartja u-t.</translation>
    </message>
    <message>
        <source>semi-implicit-euler</source>
        <extracomment>a choice of plant.integrator</extracomment>
        <translation>félimplicit Euler</translation>
    </message>
    <message>
        <source>explicit-euler</source>
        <extracomment>a choice of plant.integrator</extracomment>
        <translation>explicit Euler</translation>
    </message>
    <message>
        <source>Substeps</source>
        <extracomment>label of plant.substeps</extracomment>
        <translation>Allépések</translation>
    </message>
    <message>
        <source>The plant is integrated with steps h = δt/substeps; more substeps integrate it more accurately (and resolve its delay on a finer grid) at a higher cost.</source>
        <extracomment>help of plant.substeps</extracomment>
        <translation>A szakasz integrálása h = δt/allépések lépésközzel történik; több allépés pontosabb integrálást ad (és a késleltetést finomabb rácson bontja fel), nagyobb számítási költséggel.</translation>
    </message>
    <message>
        <source>Model kind</source>
        <extracomment>label of model.kind</extracomment>
        <translation>Modell fajtája</translation>
    </message>
    <message>
        <source>The structure the controller believes the plant has; it may differ from the plant&apos;s (a structurally wrong model). By default the plant&apos;s kind.</source>
        <extracomment>help of model.kind</extracomment>
        <translation>Az a szerkezet, amelyet a szabályozó a szakasznak tulajdonít; eltérhet a szakaszétól (szerkezetileg hibás modell). Alapértelmezés szerint a szakasz fajtája.</translation>
    </message>
    <message>
        <source>Restoring force −k·q(t−τ). Larger k makes the free oscillation faster. This is the approximate model&apos;s value (hatted), which the controller computes its force from; the further it is from the plant&apos;s, the more the adaptive deformation has to do.</source>
        <extracomment>help of model.k</extracomment>
        <translation>Visszatérítő erő: −k·q(t−τ). Nagyobb k gyorsabb szabad lengést ad. Ez a közelítő modell (kalapos) értéke, amelyből a szabályozó az erőt számítja; minél messzebb van a szakaszétól, annál többet kell tennie az adaptív deformációnak.</translation>
    </message>
    <message>
        <source>Divides the sum of the forces: m·q̈ = −g + u + d. A larger m responds more slowly to u; the adaptive iteration contracts only while the model&apos;s m̂ is not far above it. This is the approximate model&apos;s value (hatted), which the controller computes its force from; the further it is from the plant&apos;s, the more the adaptive deformation has to do.</source>
        <extracomment>help of model.m</extracomment>
        <translation>Az erők összegét osztja: m·q̈ = −g + u + d. Nagyobb m lassabban reagál u-ra; az adaptív iteráció csak addig kontraktív, amíg a modell m̂ értéke nem sokkal nagyobb nála. Ez a közelítő modell (kalapos) értéke, amelyből a szabályozó az erőt számítja; minél messzebb van a szakaszétól, annál többet kell tennie az adaptív deformációnak.</translation>
    </message>
    <message>
        <source>The restoring force acts on the state of τ seconds ago. A longer delay makes the system harder to control. This is the approximate model&apos;s value (hatted), which the controller computes its force from; the further it is from the plant&apos;s, the more the adaptive deformation has to do.</source>
        <extracomment>help of model.tau_s</extracomment>
        <translation>A visszatérítő erő a τ másodperccel korábbi állapotra hat. Hosszabb késleltetés mellett a rendszer nehezebben szabályozható. Ez a közelítő modell (kalapos) értéke, amelyből a szabályozó az erőt számítja; minél messzebb van a szakaszétól, annál többet kell tennie az adaptív deformációnak.</translation>
    </message>
    <message>
        <source>Where the van der Pol term changes sign: it pumps energy in for |q| &lt; a and damps for |q| &gt; a. This is the approximate model&apos;s value (hatted), which the controller computes its force from; the further it is from the plant&apos;s, the more the adaptive deformation has to do.</source>
        <extracomment>help of model.a</extracomment>
        <translation>Ahol a van der Pol-tag előjelet vált: |q| &lt; a esetén energiát táplál be, |q| &gt; a esetén csillapít. Ez a közelítő modell (kalapos) értéke, amelyből a szabályozó az erőt számítja; minél messzebb van a szakaszétól, annál többet kell tennie az adaptív deformációnak.</translation>
    </message>
    <message>
        <source>Strength of the van der Pol term b₁(a² − q²)q̇; larger b₁ means a stronger self-excited oscillation. This is the approximate model&apos;s value (hatted), which the controller computes its force from; the further it is from the plant&apos;s, the more the adaptive deformation has to do.</source>
        <extracomment>help of model.b1</extracomment>
        <translation>A b₁(a² − q²)q̇ van der Pol-tag erőssége; nagyobb b₁ erősebb öngerjesztett lengést jelent. Ez a közelítő modell (kalapos) értéke, amelyből a szabályozó az erőt számítja; minél messzebb van a szakaszétól, annál többet kell tennie az adaptív deformációnak.</translation>
    </message>
    <message>
        <source>Ordinary viscous damping −b₂·q̇. This is the approximate model&apos;s value (hatted), which the controller computes its force from; the further it is from the plant&apos;s, the more the adaptive deformation has to do.</source>
        <extracomment>help of model.b2</extracomment>
        <translation>Közönséges viszkózus csillapítás: −b₂·q̇. Ez a közelítő modell (kalapos) értéke, amelyből a szabályozó az erőt számítja; minél messzebb van a szakaszétól, annál többet kell tennie az adaptív deformációnak.</translation>
    </message>
    <message>
        <source>The linear part k·q of the spring. This is the approximate model&apos;s value (hatted), which the controller computes its force from; the further it is from the plant&apos;s, the more the adaptive deformation has to do.</source>
        <extracomment>help of model.k</extracomment>
        <translation>A rugó lineáris része, k·q. Ez a közelítő modell (kalapos) értéke, amelyből a szabályozó az erőt számítja; minél messzebb van a szakaszétól, annál többet kell tennie az adaptív deformációnak.</translation>
    </message>
    <message>
        <source>The cubic part k₃·q³ of the spring: the spring hardens for k₃ &gt; 0 and softens for k₃ &lt; 0. This is the approximate model&apos;s value (hatted), which the controller computes its force from; the further it is from the plant&apos;s, the more the adaptive deformation has to do.</source>
        <extracomment>help of model.k3</extracomment>
        <translation>A rugó köbös része, k₃·q³: k₃ &gt; 0 esetén a rugó keményedő, k₃ &lt; 0 esetén lágyuló. Ez a közelítő modell (kalapos) értéke, amelyből a szabályozó az erőt számítja; minél messzebb van a szakaszétól, annál többet kell tennie az adaptív deformációnak.</translation>
    </message>
    <message>
        <source>Viscous damping b·q̇. This is the approximate model&apos;s value (hatted), which the controller computes its force from; the further it is from the plant&apos;s, the more the adaptive deformation has to do.</source>
        <extracomment>help of model.b</extracomment>
        <translation>Viszkózus csillapítás: b·q̇. Ez a közelítő modell (kalapos) értéke, amelyből a szabályozó az erőt számítja; minél messzebb van a szakaszétól, annál többet kell tennie az adaptív deformációnak.</translation>
    </message>
    <message>
        <source>G = m·g·l, the largest torque gravity exerts on the pendulum (at q = ±π/2). This is the approximate model&apos;s value (hatted), which the controller computes its force from; the further it is from the plant&apos;s, the more the adaptive deformation has to do.</source>
        <extracomment>help of model.G</extracomment>
        <translation>G = m·g·l, a legnagyobb nyomaték, amelyet a gravitáció az ingára kifejt (q = ±π/2-nél). Ez a közelítő modell (kalapos) értéke, amelyből a szabályozó az erőt számítja; minél messzebb van a szakaszétól, annál többet kell tennie az adaptív deformációnak.</translation>
    </message>
    <message>
        <source>Viscous friction b·q̇ in the pivot. This is the approximate model&apos;s value (hatted), which the controller computes its force from; the further it is from the plant&apos;s, the more the adaptive deformation has to do.</source>
        <extracomment>help of model.b</extracomment>
        <translation>Viszkózus súrlódás a csuklóban: b·q̇. Ez a közelítő modell (kalapos) értéke, amelyből a szabályozó az erőt számítja; minél messzebb van a szakaszétól, annál többet kell tennie az adaptív deformációnak.</translation>
    </message>
    <message>
        <source>The spring&apos;s restoring force k·q. This is the approximate model&apos;s value (hatted), which the controller computes its force from; the further it is from the plant&apos;s, the more the adaptive deformation has to do.</source>
        <extracomment>help of model.k</extracomment>
        <translation>A rugó visszatérítő ereje, k·q. Ez a közelítő modell (kalapos) értéke, amelyből a szabályozó az erőt számítja; minél messzebb van a szakaszétól, annál többet kell tennie az adaptív deformációnak.</translation>
    </message>
    <message>
        <source>Nominal kind</source>
        <extracomment>label of nominal.kind</extracomment>
        <translation>Névleges pálya fajtája</translation>
    </message>
    <message>
        <source>sine: c + A·sin(ωt); multisine: c + Σ A·sin(ωt + φ) over 1 to 8 terms; smooth-step: a quintic rise from one position to another with zero velocity and acceleration at both ends.</source>
        <extracomment>help of nominal.kind</extracomment>
        <translation>sine: c + A·sin(ωt); multisine: c + Σ A·sin(ωt + φ) 1–8 tagon át; smooth-step: ötödfokú átmenet egyik pozícióból a másikba, mindkét végén nulla sebességgel és gyorsulással.</translation>
    </message>
    <message>
        <source>sine</source>
        <extracomment>a choice of nominal.kind</extracomment>
        <translation>szinusz</translation>
    </message>
    <message>
        <source>multisine</source>
        <extracomment>a choice of nominal.kind</extracomment>
        <translation>többszinuszos</translation>
    </message>
    <message>
        <source>smooth-step</source>
        <extracomment>a choice of nominal.kind</extracomment>
        <translation>sima lépcső</translation>
    </message>
    <message>
        <source>Amplitude A</source>
        <extracomment>label of nominal.amplitude</extracomment>
        <translation>Amplitúdó A</translation>
    </message>
    <message>
        <source>Amplitude of the nominal sine. Larger amplitudes ask for larger accelerations.</source>
        <extracomment>help of nominal.amplitude</extracomment>
        <translation>A névleges szinusz amplitúdója. Nagyobb amplitúdó nagyobb gyorsulásokat igényel.</translation>
    </message>
    <message>
        <source>Frequency ω</source>
        <extracomment>label of nominal.omega_rad_per_s</extracomment>
        <translation>Frekvencia ω</translation>
    </message>
    <message>
        <source>Angular frequency of the nominal sine. Faster motions ask for accelerations growing like ω² and make the buffer&apos;s lag more visible.</source>
        <extracomment>help of nominal.omega_rad_per_s</extracomment>
        <translation>A névleges szinusz körfrekvenciája. A gyorsabb mozgások ω²-tel növekvő gyorsulásokat igényelnek, és jobban láthatóvá teszik a puffer késését.</translation>
    </message>
    <message>
        <source>rad/s</source>
        <extracomment>unit</extracomment>
        <translation>rad/s</translation>
    </message>
    <message>
        <source>Offset c</source>
        <extracomment>label of nominal.offset</extracomment>
        <translation>Eltolás c</translation>
    </message>
    <message>
        <source>Shifts the whole nominal trajectory.</source>
        <extracomment>help of nominal.offset</extracomment>
        <translation>A teljes névleges trajektóriát eltolja.</translation>
    </message>
    <message>
        <source>Terms</source>
        <extracomment>label of nominal.terms</extracomment>
        <translation>Tagok</translation>
    </message>
    <message>
        <source>The multisine&apos;s terms, each {&quot;amplitude&quot;: A, &quot;omega_rad_per_s&quot;: ω, &quot;phase_rad&quot;: φ} (A and ω required, φ defaults to 0): 1 to 8 of them.</source>
        <extracomment>help of nominal.terms</extracomment>
        <translation>A többszinuszos pálya tagjai, mindegyik {&quot;amplitude&quot;: A, &quot;omega_rad_per_s&quot;: ω, &quot;phase_rad&quot;: φ} (A és ω kötelező, φ alapértéke 0): 1–8 darab.</translation>
    </message>
    <message>
        <source>From</source>
        <extracomment>label of nominal.from</extracomment>
        <translation>Kezdőérték</translation>
    </message>
    <message>
        <source>Where the smooth step starts (qᴺ before t_s).</source>
        <extracomment>help of nominal.from</extracomment>
        <translation>Ahonnan a sima lépcső indul (qᴺ t_s előtt).</translation>
    </message>
    <message>
        <source>To</source>
        <extracomment>label of nominal.to</extracomment>
        <translation>Végérték</translation>
    </message>
    <message>
        <source>Where the smooth step ends (qᴺ after t_s + rise_s).</source>
        <extracomment>help of nominal.to</extracomment>
        <translation>Ahol a sima lépcső véget ér (qᴺ t_s + rise_s után).</translation>
    </message>
    <message>
        <source>Start</source>
        <extracomment>label of nominal.t_s</extracomment>
        <translation>Kezdet</translation>
    </message>
    <message>
        <source>When the smooth step starts.</source>
        <extracomment>help of nominal.t_s</extracomment>
        <translation>Amikor a sima lépcső elindul.</translation>
    </message>
    <message>
        <source>Rise time</source>
        <extracomment>label of nominal.rise_s</extracomment>
        <translation>Felfutási idő</translation>
    </message>
    <message>
        <source>How long the smooth step takes; shorter rises ask for larger accelerations.</source>
        <extracomment>help of nominal.rise_s</extracomment>
        <translation>Meddig tart a sima lépcső; rövidebb felfutás nagyobb gyorsulásokat igényel.</translation>
    </message>
    <message>
        <source>Disturbance forces</source>
        <extracomment>label of disturbance</extracomment>
        <translation>Zavaró erők</translation>
    </message>
    <message>
        <source>Force terms d(t) acting on the exact plant, unknown to the model: {&quot;kind&quot;: &quot;step&quot;, &quot;t_s&quot;, &quot;amplitude&quot;}, {&quot;kind&quot;: &quot;pulse&quot;, &quot;t_s&quot;, &quot;width_s&quot;, &quot;amplitude&quot;}, {&quot;kind&quot;: &quot;sine&quot;, &quot;amplitude&quot;, &quot;omega_rad_per_s&quot;, &quot;phase_rad&quot;, &quot;t_s&quot;}.</source>
        <extracomment>help of disturbance</extracomment>
        <translation>A pontos szakaszra ható, a modell számára ismeretlen d(t) erőtagok: {&quot;kind&quot;: &quot;step&quot;, &quot;t_s&quot;, &quot;amplitude&quot;}, {&quot;kind&quot;: &quot;pulse&quot;, &quot;t_s&quot;, &quot;width_s&quot;, &quot;amplitude&quot;}, {&quot;kind&quot;: &quot;sine&quot;, &quot;amplitude&quot;, &quot;omega_rad_per_s&quot;, &quot;phase_rad&quot;, &quot;t_s&quot;}.</translation>
    </message>
    <message>
        <source>Events</source>
        <extracomment>label of events</extracomment>
        <translation>Események</translation>
    </message>
    <message>
        <source>Onset t_s</source>
        <extracomment>label of the field t_s</extracomment>
        <translation>Kezdet t_s</translation>
    </message>
    <message>
        <source>When the term starts acting (≥ 0).</source>
        <extracomment>help of the field t_s</extracomment>
        <translation>Amikor a tag hatni kezd (≥ 0).</translation>
    </message>
    <message>
        <source>Amplitude F</source>
        <extracomment>label of the field amplitude</extracomment>
        <translation>Amplitúdó F</translation>
    </message>
    <message>
        <source>The force (the peak force of a sine).</source>
        <extracomment>help of the field amplitude</extracomment>
        <translation>Az erő (szinusznál a csúcserő).</translation>
    </message>
    <message>
        <source>N</source>
        <extracomment>unit</extracomment>
        <translation>N</translation>
    </message>
    <message>
        <source>Width W</source>
        <extracomment>label of the field width_s</extracomment>
        <translation>Szélesség W</translation>
    </message>
    <message>
        <source>How long the pulse lasts (&gt; 0).</source>
        <extracomment>help of the field width_s</extracomment>
        <translation>Az impulzus időtartama (&gt; 0).</translation>
    </message>
    <message>
        <source>Angular frequency of the sine.</source>
        <extracomment>help of the field omega_rad_per_s</extracomment>
        <translation>A szinusz körfrekvenciája.</translation>
    </message>
    <message>
        <source>Phase φ₀</source>
        <extracomment>label of the field phase_rad</extracomment>
        <translation>Fázis φ₀</translation>
    </message>
    <message>
        <source>Phase of the sine at its onset.</source>
        <extracomment>help of the field phase_rad</extracomment>
        <translation>A szinusz fázisa a kezdetekor.</translation>
    </message>
    <message>
        <source>rad</source>
        <extracomment>unit</extracomment>
        <translation>rad</translation>
    </message>
    <message>
        <source>Amplitude of the term.</source>
        <extracomment>help of the field amplitude</extracomment>
        <translation>A tag amplitúdója.</translation>
    </message>
    <message>
        <source>Angular frequency of the term.</source>
        <extracomment>help of the field omega_rad_per_s</extracomment>
        <translation>A tag körfrekvenciája.</translation>
    </message>
    <message>
        <source>Phase φ</source>
        <extracomment>label of the field phase_rad</extracomment>
        <translation>Fázis φ</translation>
    </message>
    <message>
        <source>Phase of the term at t = 0.</source>
        <extracomment>help of the field phase_rad</extracomment>
        <translation>A tag fázisa t = 0-ban.</translation>
    </message>
    <message>
        <source>step</source>
        <extracomment>a kind of disturbance</extracomment>
        <translation>ugrás</translation>
    </message>
    <message>
        <source>pulse</source>
        <extracomment>a kind of disturbance</extracomment>
        <translation>impulzus</translation>
    </message>
    <message>
        <source>van der Pol oscillator</source>
        <extracomment>title of a plant kind</extracomment>
        <translation>van der Pol-oszcillátor</translation>
    </message>
    <message>
        <source>Duffing oscillator</source>
        <extracomment>title of a plant kind</extracomment>
        <translation>Duffing-oszcillátor</translation>
    </message>
    <message>
        <source>mass–spring–damper</source>
        <extracomment>title of a plant kind</extracomment>
        <translation>tömeg–rugó–csillapító</translation>
    </message>
    <message>
        <source>time of the control cycle, t_i = i·δt</source>
        <extracomment>description of a channel</extracomment>
        <translation>a szabályozási ciklus időpontja, t_i = i·δt</translation>
    </message>
    <message>
        <source>nominal position qᴺ(t_i)</source>
        <extracomment>description of a channel</extracomment>
        <translation>névleges pozíció qᴺ(t_i)</translation>
    </message>
    <message>
        <source>nominal velocity q̇ᴺ(t_i)</source>
        <extracomment>description of a channel</extracomment>
        <translation>névleges sebesség q̇ᴺ(t_i)</translation>
    </message>
    <message>
        <source>nominal acceleration q̈ᴺ(t_i)</source>
        <extracomment>description of a channel</extracomment>
        <translation>névleges gyorsulás q̈ᴺ(t_i)</translation>
    </message>
    <message>
        <source>exact plant position q_i</source>
        <extracomment>description of a channel</extracomment>
        <translation>a pontos szakasz pozíciója q_i</translation>
    </message>
    <message>
        <source>exact plant velocity q̇_i</source>
        <extracomment>description of a channel</extracomment>
        <translation>a pontos szakasz sebessége q̇_i</translation>
    </message>
    <message>
        <source>measured (noisy) position q̃_i</source>
        <extracomment>description of a channel</extracomment>
        <translation>mért (zajos) pozíció q̃_i</translation>
    </message>
    <message>
        <source>filtered position q̄_i = F_i[L]</source>
        <extracomment>description of a channel</extracomment>
        <translation>szűrt pozíció q̄_i = F_i[L]</translation>
    </message>
    <message>
        <source>filtered velocity (F_i[L] − F_i[L−1])/δt</source>
        <extracomment>description of a channel</extracomment>
        <translation>szűrt sebesség (F_i[L] − F_i[L−1])/δt</translation>
    </message>
    <message>
        <source>desired acceleration of the kinematic block</source>
        <extracomment>description of a channel</extracomment>
        <translation>a kinematikai blokk kívánt gyorsulása</translation>
    </message>
    <message>
        <source>deformed acceleration fed to the approximate model</source>
        <extracomment>description of a channel</extracomment>
        <translation>a közelítő modellnek átadott deformált gyorsulás</translation>
    </message>
    <message>
        <source>observed (filtered) acceleration of the controller</source>
        <extracomment>description of a channel</extracomment>
        <translation>a szabályozó megfigyelt (szűrt) gyorsulása</translation>
    </message>
    <message>
        <source>realised acceleration (q̇_{i+1} − q̇_i)/δt</source>
        <extracomment>description of a channel</extracomment>
        <translation>megvalósult gyorsulás (q̇_{i+1} − q̇_i)/δt</translation>
    </message>
    <message>
        <source>control force u_i from the approximate model</source>
        <extracomment>description of a channel</extracomment>
        <translation>a közelítő modellből számított u_i vezérlő erő</translation>
    </message>
    <message>
        <source>angle of the abstract rotation φ_i (0 when none was made)</source>
        <extracomment>description of a channel</extracomment>
        <translation>az absztrakt forgatás szöge φ_i (0, ha nem történt forgatás)</translation>
    </message>
    <message>
        <source>L = 5, no adaptation: the imprecise model alone</source>
        <extracomment>description of the preset paper-L5-nonadaptive</extracomment>
        <translation>L = 5, adaptáció nélkül: csak a pontatlan modell</translation>
    </message>
    <message>
        <source>L = 5, adaptive (R = 1e4, λa = 0.9): the default scenario</source>
        <extracomment>description of the preset paper-L5-adaptive</extracomment>
        <translation>L = 5, adaptív (R = 1e4, λa = 0.9): az alapértelmezett forgatókönyv</translation>
    </message>
    <message>
        <source>L = 25, no adaptation: a long filter window</source>
        <extracomment>description of the preset paper-L25-nonadaptive</extracomment>
        <translation>L = 25, adaptáció nélkül: hosszú szűrőablak</translation>
    </message>
    <message>
        <source>L = 25, adaptive: a long filter window</source>
        <extracomment>description of the preset paper-L25-adaptive</extracomment>
        <translation>L = 25, adaptív: hosszú szűrőablak</translation>
    </message>
    <message>
        <source>L = 10, adaptive</source>
        <extracomment>description of the preset paper-L10-adaptive</extracomment>
        <translation>L = 10, adaptív</translation>
    </message>
    <message>
        <source>L = 10, no adaptation</source>
        <extracomment>description of the preset paper-L10-nonadaptive</extracomment>
        <translation>L = 10, adaptáció nélkül</translation>
    </message>
    <message>
        <source>L = 5, measurement noise 0.02, no adaptation</source>
        <extracomment>description of the preset paper-L5-noise-nonadaptive</extracomment>
        <translation>L = 5, mérési zaj 0.02, adaptáció nélkül</translation>
    </message>
    <message>
        <source>L = 5, measurement noise 0.02, adaptive</source>
        <extracomment>description of the preset paper-L5-noise-adaptive</extracomment>
        <translation>L = 5, mérési zaj 0.02, adaptív</translation>
    </message>
    <message>
        <source>L = 10, measurement noise 0.02, no adaptation</source>
        <extracomment>description of the preset paper-L10-noise-nonadaptive</extracomment>
        <translation>L = 10, mérési zaj 0.02, adaptáció nélkül</translation>
    </message>
    <message>
        <source>L = 10, measurement noise 0.02, adaptive</source>
        <extracomment>description of the preset paper-L10-noise-adaptive</extracomment>
        <translation>L = 10, mérési zaj 0.02, adaptív</translation>
    </message>
    <message>
        <source>δt = 10 ms, L = 5, measurement noise 0.02, adaptive</source>
        <extracomment>description of the preset paper-dt10ms-noise-adaptive</extracomment>
        <translation>δt = 10 ms, L = 5, mérési zaj 0.02, adaptív</translation>
    </message>
    <message>
        <source>δt = 10 ms, L = 5, measurement noise 0.02, no adaptation</source>
        <extracomment>description of the preset paper-dt10ms-noise-nonadaptive</extracomment>
        <translation>δt = 10 ms, L = 5, mérési zaj 0.02, adaptáció nélkül</translation>
    </message>
    <message>
        <source>RFPT instead of the rotation, no noise: it tracks as the rotation does</source>
        <extracomment>description of the preset beyond-rfpt-L5</extracomment>
        <translation>RFPT a forgatás helyett, zaj nélkül: úgy követ, mint a forgatás</translation>
    </message>
    <message>
        <source>RFPT with measurement noise 0.02 and the default K = 1e5: it diverges</source>
        <extracomment>description of the preset beyond-rfpt-L5-noise</extracomment>
        <translation>RFPT 0.02 mérési zajjal és az alapértelmezett K = 1e5-tel: divergál</translation>
    </message>
    <message>
        <source>RFPT with noise 0.02, K = 1e7 and A = 1e-7: a larger K keeps it tracking</source>
        <extracomment>description of the preset beyond-rfpt-L5-noise-K1e7</extracomment>
        <translation>RFPT 0.02 zajjal, K = 1e7 és A = 1e-7: nagyobb K mellett követ</translation>
    </message>
    <message>
        <source>the load quadruples at 5 s (m = 1.5 → 6): the adaptation absorbs it</source>
        <extracomment>description of the preset beyond-mass-jump</extracomment>
        <translation>a terhelés az 5. másodpercben megnégyszereződik (m = 1.5 → 6): az adaptáció kiegyenlíti</translation>
    </message>
    <message>
        <source>m falls below the model&apos;s m̂ = 1 at 5 s (m = 0.5): the iteration stops contracting</source>
        <extracomment>description of the preset beyond-mass-drop</extracomment>
        <translation>m az 5. másodpercben a modell m̂ = 1 értéke alá esik (m = 0.5): az iteráció megszűnik kontraktív lenni</translation>
    </message>
    <message>
        <source>a finger on the axle: the damping b₂ rises eightfold at 5 s (2.5 → 20)</source>
        <extracomment>description of the preset beyond-damping-jump</extracomment>
        <translation>egy ujj a tengelyen: a b₂ csillapítás az 5. másodpercben nyolcszorosára nő (2.5 → 20)</translation>
    </message>
    <message>
        <source>a constant load of 50 N from 4 s on</source>
        <extracomment>description of the preset beyond-load-step</extracomment>
        <translation>állandó 50 N terhelés a 4. másodperctől</translation>
    </message>
    <message>
        <source>a kick of 400 N for 50 ms at 3 s</source>
        <extracomment>description of the preset beyond-kick</extracomment>
        <translation>400 N-os, 50 ms-os lökés a 3. másodpercben</translation>
    </message>
    <message>
        <source>a hardening-spring Duffing plant with its Duffing model</source>
        <extracomment>description of the preset beyond-duffing</extracomment>
        <translation>keményedő rugós Duffing-szakasz a saját Duffing-modelljével</translation>
    </message>
    <message>
        <source>a Duffing plant with a model that lacks the cubic term (a mass-spring-damper)</source>
        <extracomment>description of the preset beyond-duffing-linear-model</extracomment>
        <translation>Duffing-szakasz köbös tag nélküli modellel (tömeg–rugó–csillapító)</translation>
    </message>
    <message>
        <source>a pendulum swung smoothly from 0 to 1 rad (t = 1 s, rise 1 s)</source>
        <extracomment>description of the preset beyond-pendulum-step</extracomment>
        <translation>simán 0-ról 1 rad-ra lendített inga (t = 1 s, felfutás 1 s)</translation>
    </message>
    <message>
        <source>a two-tone nominal: 0.1 + 0.7·sin 2t + 0.3·sin(5t + 0.5)</source>
        <extracomment>description of the preset beyond-multisine</extracomment>
        <translation>kéthangú névleges pálya: 0.1 + 0.7·sin 2t + 0.3·sin(5t + 0.5)</translation>
    </message>
    <message>
        <source>a finite number</source>
        <extracomment>what a value must be</extracomment>
        <translation>véges szám</translation>
    </message>
    <message>
        <source>a finite number &gt; 0</source>
        <extracomment>what a value must be</extracomment>
        <translation>véges szám, &gt; 0</translation>
    </message>
    <message>
        <source>a finite number &gt;= 0</source>
        <extracomment>what a value must be</extracomment>
        <translation>véges szám, &gt;= 0</translation>
    </message>
    <message>
        <source>a number from 0 to 1</source>
        <extracomment>what a value must be</extracomment>
        <translation>szám 0 és 1 között</translation>
    </message>
    <message>
        <source>a finite number other than 0</source>
        <extracomment>what a value must be</extracomment>
        <translation>0-tól különböző véges szám</translation>
    </message>
    <message>
        <source>a number from -1 to 1 other than 0</source>
        <extracomment>what a value must be</extracomment>
        <translation>0-tól különböző szám −1 és 1 között</translation>
    </message>
    <message>
        <source>non-adaptive</source>
        <extracomment>a controller, as legends and the metrics table name it</extracomment>
        <translation>nem adaptív</translation>
    </message>
    <message>
        <source>adaptive</source>
        <extracomment>a controller, as legends and the metrics table name it</extracomment>
        <translation>adaptív</translation>
    </message>
    <message>
        <source>abstract rotation</source>
        <extracomment>a controller, as legends and the metrics table name it</extracomment>
        <translation>absztrakt forgatás</translation>
    </message>
    <message>
        <source>RFPT</source>
        <extracomment>a controller, as legends and the metrics table name it</extracomment>
        <translation>RFPT</translation>
    </message>
    <message>
        <source>adaptive (RFPT)</source>
        <extracomment>a controller, as legends and the metrics table name it</extracomment>
        <translation>adaptív (RFPT)</translation>
    </message>
    <message>
        <source>SplitMix64 seed of the measurement noise (docs/method.md §4): the same seed gives the same noise on every machine, and every controller of a comparison gets the same sequence.</source>
        <extracomment>help of seed</extracomment>
        <translation>A mérési zaj SplitMix64-magja (docs/method.md §4): ugyanaz a mag minden gépen ugyanazt a zajt adja, és egy összehasonlítás minden szabályozója ugyanazt a sorozatot kapja.</translation>
    </message>
    <message>
        <source>abstract-rotation: the multiple-components iteration of the seed paper, which rotates a buffer of positions. rfpt: the single-variable Robust Fixed Point Transformation it generalises, which deforms the acceleration itself (docs/method.md §9.2).</source>
        <extracomment>help of controller.deformation</extracomment>
        <translation>abstract-rotation: a kiinduló cikk többkomponensű iterációja, amely pozíciók pufferét forgatja. rfpt: az általa általánosított egyváltozós robusztus fixpont-transzformáció, amely magát a gyorsulást deformálja (docs/method.md §9.2).</translation>
    </message>
    <message>
        <source>Changes of parameters during the run: {&quot;t_s&quot;: T, &quot;set&quot;: {KEY: VALUE, …}} takes effect at the start of the first cycle with t ≥ T. KEY is a parameter of the plant or the model (not tau_s), noise_amplitude, controller.adaptive, Lambda_per_s, R, lambda_a, or controller.rfpt.K, B, A.</source>
        <extracomment>help of events</extracomment>
        <translation>Paraméterváltozások futás közben: {&quot;t_s&quot;: T, &quot;set&quot;: {KULCS: ÉRTÉK, …}} az első olyan ciklus elején lép életbe, amelyre t ≥ T. A KULCS a szakasz vagy a modell egy paramétere (a tau_s kivételével), noise_amplitude, controller.adaptive, Lambda_per_s, R, lambda_a, vagy controller.rfpt.K, B, A.</translation>
    </message>
    <message>
        <source>RFPT deformation</source>
        <extracomment>title of the parameters&apos; box of a deformation</extracomment>
        <translation>RFPT-deformáció</translation>
    </message>
    <message>
        <source>The Robust Fixed Point Transformation (docs/method.md §9.2)</source>
        <extracomment>tooltip of the parameters&apos; box of a deformation</extracomment>
        <translation>A robusztus fixpont-transzformáció (RFPT, docs/method.md §9.2)</translation>
    </message>
</context>
<context>
    <name>fpi::ui::EventMarkers</name>
    <message>
        <source>load %1 %2</source>
        <translation>terhelés %1 %2</translation>
    </message>
    <message>
        <source>kick %1 %2 · %3 ms</source>
        <translation>lökés %1 %2 · %3 ms</translation>
    </message>
    <message>
        <source>sine force %1 %2 · ω = %3 rad/s</source>
        <translation>szinuszos erő %1 %2 · ω = %3 rad/s</translation>
    </message>
    <message>
        <source>adaptation on</source>
        <translation>adaptáció be</translation>
    </message>
    <message>
        <source>adaptation off</source>
        <translation>adaptáció ki</translation>
    </message>
</context>
<context>
    <name>fpi::ui::Figures</name>
    <message>
        <source>realised</source>
        <translation>megvalósult</translation>
    </message>
    <message>
        <source>nominal</source>
        <translation>névleges</translation>
    </message>
    <message>
        <source>deformed</source>
        <translation>deformált</translation>
    </message>
    <message>
        <source>desired</source>
        <translation>kívánt</translation>
    </message>
    <message>
        <source>Trajectory and nominal</source>
        <translation>Trajektória és névleges pálya</translation>
    </message>
    <message>
        <source>time</source>
        <translation>idő</translation>
    </message>
    <message>
        <source>position</source>
        <translation>pozíció</translation>
    </message>
    <message>
        <source>Phase portrait</source>
        <translation>Fázisportré</translation>
    </message>
    <message>
        <source>position q</source>
        <translation>pozíció q</translation>
    </message>
    <message>
        <source>velocity q̇</source>
        <translation>sebesség q̇</translation>
    </message>
    <message>
        <source>Nominal, desired, deformed and realised acceleration</source>
        <translation>Névleges, kívánt, deformált és megvalósult gyorsulás</translation>
    </message>
    <message>
        <source>acceleration</source>
        <translation>gyorsulás</translation>
    </message>
    <message>
        <source>Control force</source>
        <translation>Vezérlő erő</translation>
    </message>
    <message>
        <source>control force u</source>
        <translation>vezérlő erő u</translation>
    </message>
    <message>
        <source>Angle of the abstract rotation</source>
        <translation>Az absztrakt forgatás szöge</translation>
    </message>
    <message>
        <source>rotation angle φ</source>
        <translation>forgatási szög φ</translation>
    </message>
    <message>
        <source>Tracking error</source>
        <translation>Követési hiba</translation>
    </message>
    <message>
        <source>tracking error e = qᴺ − q</source>
        <translation>követési hiba e = qᴺ − q</translation>
    </message>
    <message>
        <source>diverged at t = %1 s</source>
        <translation>divergált: t = %1 s</translation>
    </message>
    <message>
        <source> ≡ 0: no rotation without adaptation</source>
        <translation> ≡ 0: adaptáció nélkül nincs forgatás</translation>
    </message>
    <message>
        <source>stopped at t = %1 s of %2 s (%3)</source>
        <translation>leállítva: t = %1 s / %2 s (%3)</translation>
    </message>
    <message>
        <source>running: t = %1 s of %2 s</source>
        <translation>fut: t = %1 s / %2 s</translation>
    </message>
    <message>
        <source>completed, T = %1 s (%2 cycles)</source>
        <translation>befejeződött, T = %1 s (%2 ciklus)</translation>
    </message>
    <message>
        <source>cannot write &apos;%1&apos;: %2</source>
        <translation>nem írható: &apos;%1&apos;: %2</translation>
    </message>
    <message>
        <source>invalid image size %1 × %2</source>
        <translation>érvénytelen képméret: %1 × %2</translation>
    </message>
    <message>
        <source>a plot can only be drawn in the GUI thread</source>
        <translation>grafikon csak a GUI-szálban rajzolható</translation>
    </message>
    <message>
        <source>the directory &apos;%1&apos; does not exist</source>
        <translation>a(z) &apos;%1&apos; mappa nem létezik</translation>
    </message>
    <message>
        <source>it is a directory</source>
        <translation>ez egy mappa</translation>
    </message>
    <message>
        <source>the image could not be written</source>
        <translation>a kép nem írható ki</translation>
    </message>
    <message>
        <source>cannot write &apos;%1&apos;: drawing a figure needs a QApplication</source>
        <translation>nem írható: &apos;%1&apos;: az ábra rajzolásához QApplication kell</translation>
    </message>
    <message>
        <source>the image could not be drawn</source>
        <translation>a képet nem sikerült megrajzolni</translation>
    </message>
</context>
<context>
    <name>fpi::ui::LanguageMenu</name>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Nyelv</translation>
    </message>
</context>
<context>
    <name>fpi::ui::MainWindow</name>
    <message>
        <source>0.1× real time</source>
        <translation>0,1× valós idő</translation>
    </message>
    <message>
        <source>0.2× real time</source>
        <translation>0,2× valós idő</translation>
    </message>
    <message>
        <source>0.5× real time</source>
        <translation>0,5× valós idő</translation>
    </message>
    <message>
        <source>1× real time</source>
        <translation>1× valós idő</translation>
    </message>
    <message>
        <source>2× real time</source>
        <translation>2× valós idő</translation>
    </message>
    <message>
        <source>5× real time</source>
        <translation>5× valós idő</translation>
    </message>
    <message>
        <source>10× real time</source>
        <translation>10× valós idő</translation>
    </message>
    <message>
        <source>As fast as possible</source>
        <translation>Lehető leggyorsabban</translation>
    </message>
    <message>
        <source>Computing the run again for its full trajectory…</source>
        <translation>A futás újraszámítása a teljes trajektóriáért…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Mégse</translation>
    </message>
    <message>
        <source>the export was cancelled</source>
        <translation>az exportálás megszakadt</translation>
    </message>
    <message>
        <source>Export figures</source>
        <translation>Ábrák exportálása</translation>
    </message>
    <message>
        <source>All six plots (into a folder)</source>
        <translation>Mind a hat grafikon (egy mappába)</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Tallózás…</translation>
    </message>
    <message>
        <source>Plot</source>
        <translation>Grafikon</translation>
    </message>
    <message>
        <source>Format</source>
        <translation>Formátum</translation>
    </message>
    <message>
        <source>Size (px)</source>
        <translation>Méret (px)</translation>
    </message>
    <message>
        <source>Save to</source>
        <translation>Mentés ide</translation>
    </message>
    <message>
        <source>Folder for the figures</source>
        <translation>Az ábrák mappája</translation>
    </message>
    <message>
        <source>Export figure</source>
        <translation>Ábra exportálása</translation>
    </message>
    <message>
        <source>Image (*.%1)</source>
        <translation>Kép (*.%1)</translation>
    </message>
    <message>
        <source>Export data</source>
        <translation>Adatok exportálása</translation>
    </message>
</context>
<context>
    <name>fpi::ui::RunText</name>
    <message>
        <source>|q| &gt; 1e6</source>
        <translation>|q| &gt; 1e6</translation>
    </message>
    <message>
        <source>buffer norm ≥ R</source>
        <translation>puffernorma ≥ R</translation>
    </message>
    <message>
        <source>non-finite value of %1</source>
        <translation>nem véges érték: %1</translation>
    </message>
    <message>
        <source>non-finite value</source>
        <translation>nem véges érték</translation>
    </message>
    <message>
        <source>stopped by the user</source>
        <translation>a felhasználó leállította</translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>megszakítva</translation>
    </message>
</context>
<context>
    <name>fpi::ui::SweepFigure</name>
    <message>
        <source>diverged (%1)</source>
        <translation>divergált (%1)</translation>
    </message>
    <message>
        <source>rms tracking error over %1 runs</source>
        <translation>rms követési hiba %1 futáson</translation>
    </message>
    <message>
        <source> — %1 of %2 diverged (marked ×)</source>
        <translation> — %2 futásból %1 divergált (× jelöli)</translation>
    </message>
    <message>
        <source> — none diverged</source>
        <translation> — egyik sem divergált</translation>
    </message>
    <message>
        <source> — %1 not run</source>
        <translation> — %1 nem futott</translation>
    </message>
    <message>
        <source>rms_error (converged runs)</source>
        <translation>rms_error (konvergált futások)</translation>
    </message>
    <message>
        <source>rms error of q (m)</source>
        <translation>q rms hibája (m)</translation>
    </message>
    <message>
        <source>rms error of q (m), log scale</source>
        <translation>q rms hibája (m), logaritmikus skála</translation>
    </message>
    <message>
        <source>current scenario</source>
        <translation>aktuális forgatókönyv</translation>
    </message>
    <message>
        <source>one map per value of %1</source>
        <translation>%1 minden értékére egy térkép</translation>
    </message>
    <message>
        <source>%1 maps, one per value of %2, would be too many for one figure (at most %3); the results are in sweep.csv</source>
        <translation>%1 térkép (%2 minden értékére egy) túl sok lenne egy ábrához (legfeljebb %3); az eredmények a sweep.csv fájlban vannak</translation>
    </message>
</context>
<context>
    <name>fpi::ui::TuneFigure</name>
    <message>
        <source>tune of %1: no point evaluated</source>
        <translation>%1 hangolása: egyetlen pont sem lett kiértékelve</translation>
    </message>
    <message>
        <source>best %1 %2 at evaluation %3 of %4</source>
        <translation>legjobb %1: %2, a(z) %3. kiértékelésnél (összesen %4)</translation>
    </message>
    <message>
        <source>best worst-variant %1 %2 at evaluation %3 of %4</source>
        <translation>legjobb %1 a legrosszabb változatra: %2, a(z) %3. kiértékelésnél (összesen %4)</translation>
    </message>
    <message>
        <source>best mean %1 %2 at evaluation %3 of %4</source>
        <translation>legjobb átlagos %1: %2, a(z) %3. kiértékelésnél (összesen %4)</translation>
    </message>
    <message>
        <source>best so far</source>
        <translation>eddigi legjobb</translation>
    </message>
    <message>
        <source>global phase</source>
        <translation>globális szakasz</translation>
    </message>
    <message>
        <source>local phase</source>
        <translation>lokális szakasz</translation>
    </message>
    <message>
        <source>the scenario&apos;s own values</source>
        <translation>a forgatókönyv saját értékei</translation>
    </message>
    <message>
        <source>diverged (%1)</source>
        <translation>divergált (%1)</translation>
    </message>
    <message>
        <source>evaluation</source>
        <translation>kiértékelés</translation>
    </message>
    <message>
        <source>%1 of the worst variant</source>
        <translation>a legrosszabb változat %1 értéke</translation>
    </message>
    <message>
        <source>mean %1 of the variants</source>
        <translation>a változatok átlagos %1 értéke</translation>
    </message>
    <message>
        <source>best point</source>
        <translation>legjobb pont</translation>
    </message>
</context>
<context>
    <name>fpisim</name>
    <message>
        <source>empty plot name in &apos;%1&apos; (valid: %2)</source>
        <translation>üres grafikonnév itt: &apos;%1&apos; (érvényesek: %2)</translation>
    </message>
    <message>
        <source>unknown plot &apos;%1&apos; (valid: %2)</source>
        <translation>ismeretlen grafikon: &apos;%1&apos; (érvényesek: %2)</translation>
    </message>
    <message>
        <source>plot &apos;%1&apos; named twice</source>
        <translation>a(z) &apos;%1&apos; grafikon kétszer szerepel</translation>
    </message>
    <message>
        <source>the plot &apos;%1&apos; is not one an animation can draw</source>
        <translation>a(z) &apos;%1&apos; grafikont animáció nem rajzolhatja</translation>
    </message>
    <message>
        <source>--animate draws one run; it excludes --%1</source>
        <translation>a --animate egy futást rajzol; nem adható meg mellé: --%1</translation>
    </message>
    <message>
        <source>--animate: &apos;%1&apos; is neither a .gif nor an .mp4 file</source>
        <translation>--animate: &apos;%1&apos; se nem .gif, se nem .mp4 fájl</translation>
    </message>
    <message>
        <source>--animate: &apos;%1&apos; is a directory</source>
        <translation>--animate: &apos;%1&apos; egy könyvtár</translation>
    </message>
    <message>
        <source>--animate: the directory &apos;%1&apos; does not exist</source>
        <translation>--animate: a(z) &apos;%1&apos; könyvtár nem létezik</translation>
    </message>
    <message>
        <source>--fps must be a whole number of frames per second, at least 1, got &apos;%1&apos;</source>
        <translation>a --fps legalább 1 egész képkocka/s lehet, a megadott érték &apos;%1&apos;</translation>
    </message>
    <message>
        <source>--speed must be a number (simulated seconds per second), got &apos;%1&apos;</source>
        <translation>a --speed szám kell legyen (szimulált másodperc másodpercenként), a megadott érték &apos;%1&apos;</translation>
    </message>
    <message>
        <source>--animate-size must be WxH in pixels, got &apos;%1&apos;</source>
        <translation>a --animate-size SZxM alakú képpontméret, a megadott érték &apos;%1&apos;</translation>
    </message>
    <message>
        <source>--speed and --fps: %1</source>
        <translation>--speed és --fps: %1</translation>
    </message>
    <message>
        <source>With --headless: write the run as it unfolds to FILE.gif (or FILE.mp4 when built with FFmpeg); --out is then optional.</source>
        <translation>A --headless mellett: a futás kibontakozása a FILE.gif (vagy FFmpeg-gel készült változatban a FILE.mp4) fájlba; a --out ekkor elhagyható.</translation>
    </message>
    <message>
        <source>With --animate: frames per second (default 15 for GIF, 25 for MP4; GIF at most 50).</source>
        <translation>A --animate mellett: képkocka másodpercenként (alapértelmezés GIF-nél 15, MP4-nél 25; GIF-nél legfeljebb 50).</translation>
    </message>
    <message>
        <source>With --animate: simulated seconds per second of animation (default 1).</source>
        <translation>A --animate mellett: szimulált másodperc az animáció egy másodpercére (alapértelmezés 1).</translation>
    </message>
    <message>
        <source>With --animate: the frame size in pixels, at most 3840x2160 (default 960x540).</source>
        <translation>A --animate mellett: a képkocka mérete képpontban, legfeljebb 3840x2160 (alapértelmezés 960x540).</translation>
    </message>
    <message>
        <source>--%1 needs --animate</source>
        <translation>a --%1 csak a --animate mellett adható meg</translation>
    </message>
    <message>
        <source>--animate needs --headless (in the window: File, Export animation)</source>
        <translation>a --animate csak a --headless mellett adható meg (az ablakban: Fájl, Animáció exportálása)</translation>
    </message>
    <message>
        <source>--plots needs --animate with --headless (or --presentation in the window)</source>
        <translation>a --plots a --headless mellett csak a --animate-tel adható meg (az ablakban a --presentation-nel)</translation>
    </message>
    <message>
        <source>--%1 needs --out DIR</source>
        <translation>a --%1 csak a --out KÖNYVTÁR mellett adható meg</translation>
    </message>
    <message>
        <source>--animate: cannot write &apos;%1&apos;: %2</source>
        <translation>--animate: a(z) &apos;%1&apos; nem írható: %2</translation>
    </message>
    <message>
        <source>the environment variable FPI_LOCKSTEP must be off, sse2, avx2 or avx512, got &apos;%1&apos;</source>
        <translation>az FPI_LOCKSTEP környezeti változó értéke off, sse2, avx2 vagy avx512 legyen, a megadott érték &apos;%1&apos;</translation>
    </message>
    <message>
        <source>--sweep %1 is given twice: give all its values in one --sweep</source>
        <translation>a --sweep %1 kétszer szerepel: minden értékét egyetlen --sweep adja meg</translation>
    </message>
    <message>
        <source>--screenshot: &apos;%1&apos; is a directory</source>
        <translation>--screenshot: a(z) &apos;%1&apos; könyvtár</translation>
    </message>
    <message>
        <source>--screenshot: the directory &apos;%1&apos; does not exist</source>
        <translation>--screenshot: a(z) &apos;%1&apos; könyvtár nem létezik</translation>
    </message>
    <message>
        <source>--screenshot: cannot write &apos;%1&apos;: %2</source>
        <translation>--screenshot: a(z) &apos;%1&apos; nem írható: %2</translation>
    </message>
    <message>
        <source>--out &apos;%1&apos;: &apos;%2&apos; is not a directory</source>
        <translation>--out &apos;%1&apos;: a(z) &apos;%2&apos; nem könyvtár</translation>
    </message>
    <message>
        <source>--out &apos;%1&apos;: cannot write in &apos;%2&apos;: %3</source>
        <translation>--out &apos;%1&apos;: a(z) &apos;%2&apos; könyvtárba nem lehet írni: %3</translation>
    </message>
    <message>
        <source>With --headless: tune KEY=LO:HI (repeatable): search the box for the values with the smallest --objective; writes tune.csv, tune.json, best.json and tune.png.</source>
        <translation>A --headless mellett: hangolás KEY=LO:HI alakban (többször is megadható): a tartományban a legkisebb --objective értéket adó értékek keresése; a tune.csv, tune.json, best.json és tune.png fájlokat írja.</translation>
    </message>
    <message>
        <source>With --tune: vary KEY=V1,V2,... or KEY=START:STOP:STEP (repeatable: every combination is a variant, run at each point).</source>
        <translation>A --tune mellett: változtatás KEY=V1,V2,... vagy KEY=START:STOP:STEP alakban (többször is megadható: minden kombináció egy változat, amely minden pontban lefut).</translation>
    </message>
    <message>
        <source>With --tune: the metric of metrics.json to minimise: rms_error (default), max_abs_error, iae, ise, rms_u, max_abs_u or control_effort.</source>
        <translation>A --tune mellett: a metrics.json minimalizálandó mérőszáma: rms_error (alapértelmezés), max_abs_error, iae, ise, rms_u, max_abs_u vagy control_effort.</translation>
    </message>
    <message>
        <source>With --over: a point&apos;s objective is its worst variant&apos;s (worst, the default) or the variants&apos; mean (mean).</source>
        <translation>A --over mellett: egy pont célértéke a legrosszabb változaté (worst, alapértelmezés) vagy a változatok átlaga (mean).</translation>
    </message>
    <message>
        <source>With --tune: at most N points evaluated, each one run per variant (default 300).</source>
        <translation>A --tune mellett: legfeljebb N kiértékelt pont, mindegyik változatonként egy futással (alapértelmezés 300).</translation>
    </message>
    <message>
        <source>--%1 needs --tune</source>
        <translation>a --%1 csak a --tune mellett adható meg</translation>
    </message>
    <message>
        <source>--robust needs --over</source>
        <translation>a --robust csak a --over mellett adható meg</translation>
    </message>
    <message>
        <source>--tune excludes --%1</source>
        <translation>a --tune mellé nem adható meg: --%1</translation>
    </message>
    <message>
        <source>--over %1 is given twice: give all its values in one --over</source>
        <translation>a --over %1 kétszer szerepel: minden értékét egyetlen --over adja meg</translation>
    </message>
    <message>
        <source>--budget must be an integer from 1 to %1, got &apos;%2&apos;</source>
        <translation>a --budget 1 és %1 közötti egész szám legyen, a megadott érték &apos;%2&apos;</translation>
    </message>
    <message>
        <source>--jobs needs --sweep or --tune</source>
        <translation>a --jobs csak a --sweep vagy a --tune mellett adható meg</translation>
    </message>
</context>
</TS>
