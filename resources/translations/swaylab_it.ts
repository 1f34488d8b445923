<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="it_IT">
<context>
    <name>ClinicalMeasures</name>
    <message>
        <source>Equilibrium score, %1: %2</source>
        <translation>Punteggio di equilibrio, %1: %2</translation>
    </message>
    <message>
        <source>100: no sway; 0: sway reaching the limits of stability (NeuroCom's definition).</source>
        <translation>100: nessuna oscillazione; 0: oscillazione fino ai limiti di stabilità (definizione NeuroCom).</translation>
    </message>
    <message>
        <source>not compared</source>
        <translation>non confrontato</translation>
    </message>
    <message>
        <source>The trial has no condition: set it on the patient page.</source>
        <translation>La prova non ha una condizione: la imposti nella pagina del paziente.</translation>
    </message>
    <message>
        <source>No birth date: the age group is unknown.</source>
        <translation>Nessuna data di nascita: la fascia d'età è sconosciuta.</translation>
    </message>
    <message>
        <source>Higher than in 95 % of healthy %1.</source>
        <translation>Più alto che nel 95 % delle persone sane (%1).</translation>
    </message>
    <message>
        <source>Lower than in 95 % of healthy %1.</source>
        <translation>Più basso che nel 95 % delle persone sane (%1).</translation>
    </message>
    <message>
        <source>Higher than in %1 % of healthy %2.</source>
        <translation>Più alto che nel %1 % delle persone sane (%2).</translation>
    </message>
    <message>
        <source>Lower than in %1 % of healthy %2.</source>
        <translation>Più basso che nel %1 % delle persone sane (%2).</translation>
    </message>
    <message>
        <source>Romberg quotient</source>
        <translation>Quoziente di Romberg</translation>
    </message>
    <message>
        <source>Romberg quotient on foam</source>
        <translation>Quoziente di Romberg su gommapiuma</translation>
    </message>
    <message>
        <source>eyes closed / eyes open, firm</source>
        <translation>occhi chiusi / occhi aperti, superficie rigida</translation>
    </message>
    <message>
        <source>eyes closed / eyes open, foam</source>
        <translation>occhi chiusi / occhi aperti, gommapiuma</translation>
    </message>
    <message>
        <source>Somatosensory ratio</source>
        <translation>Rapporto somatosensoriale</translation>
    </message>
    <message>
        <source>mCTSIB: eyes closed firm / eyes open firm</source>
        <translation>mCTSIB: occhi chiusi rigida / occhi aperti rigida</translation>
    </message>
    <message>
        <source>Visual ratio</source>
        <translation>Rapporto visivo</translation>
    </message>
    <message>
        <source>mCTSIB: eyes open foam / eyes open firm</source>
        <translation>mCTSIB: occhi aperti gommapiuma / occhi aperti rigida</translation>
    </message>
    <message>
        <source>Vestibular ratio</source>
        <translation>Rapporto vestibolare</translation>
    </message>
    <message>
        <source>mCTSIB: eyes closed foam / eyes open firm</source>
        <translation>mCTSIB: occhi chiusi gommapiuma / occhi aperti rigida</translation>
    </message>
    <message>
        <source>%1 (%2), %3: %4</source>
        <translation>%1 (%2), %3: %4</translation>
    </message>
    <message>
        <source>Trunk sway from the IMU: the norm tables have no trunk measures.</source>
        <translation>Oscillazione del tronco dall'IMU: le tabelle normative non hanno misure del tronco.</translation>
    </message>
</context>
<context>
    <name>Devices</name>
    <message>
        <source>Simulator</source>
        <translation>Simulatore</translation>
    </message>
    <message>
        <source>Serial device (SwayLab line protocol)</source>
        <translation>Dispositivo seriale (protocollo SwayLab)</translation>
    </message>
    <message>
        <source>serial port</source>
        <translation>porta seriale</translation>
    </message>
    <message>
        <source>Wii Balance Board</source>
        <translation>Wii Balance Board</translation>
    </message>
    <message>
        <source>event device</source>
        <translation>dispositivo di eventi</translation>
    </message>
    <message>
        <source>Replay a recording</source>
        <translation>Riproduci una registrazione</translation>
    </message>
    <message>
        <source>recording file</source>
        <translation>file di registrazione</translation>
    </message>
</context>
<context>
    <name>Measures</name>
    <message>
        <source>mean distance</source>
        <translation>distanza media</translation>
    </message>
    <message>
        <source>RMS distance</source>
        <translation>distanza RMS</translation>
    </message>
    <message>
        <source>range</source>
        <translation>escursione</translation>
    </message>
    <message>
        <source>path length</source>
        <translation>lunghezza del percorso</translation>
    </message>
    <message>
        <source>mean velocity</source>
        <translation>velocità media</translation>
    </message>
    <message>
        <source>mean frequency</source>
        <translation>frequenza media</translation>
    </message>
    <message>
        <source>95 % ellipse area</source>
        <translation>area dell'ellisse al 95 %</translation>
    </message>
    <message>
        <source>95 % circle area</source>
        <translation>area del cerchio al 95 %</translation>
    </message>
    <message>
        <source>sway area per second</source>
        <translation>area di oscillazione al secondo</translation>
    </message>
    <message>
        <source>fractal dimension</source>
        <translation>dimensione frattale</translation>
    </message>
    <message>
        <source>total power</source>
        <translation>potenza totale</translation>
    </message>
    <message>
        <source>median frequency (F50)</source>
        <translation>frequenza mediana (F50)</translation>
    </message>
    <message>
        <source>95 % power frequency (F95)</source>
        <translation>frequenza al 95 % della potenza (F95)</translation>
    </message>
    <message>
        <source>centroidal frequency</source>
        <translation>frequenza centroide</translation>
    </message>
    <message>
        <source>frequency dispersion</source>
        <translation>dispersione in frequenza</translation>
    </message>
    <message>
        <source>mean power frequency</source>
        <translation>frequenza media di potenza</translation>
    </message>
    <message>
        <source>equilibrium score</source>
        <translation>punteggio di equilibrio</translation>
    </message>
    <message>
        <source>reaction time</source>
        <translation>tempo di reazione</translation>
    </message>
    <message>
        <source>movement velocity</source>
        <translation>velocità del movimento</translation>
    </message>
    <message>
        <source>endpoint excursion</source>
        <translation>escursione al punto finale</translation>
    </message>
    <message>
        <source>maximum excursion</source>
        <translation>escursione massima</translation>
    </message>
    <message>
        <source>directional control</source>
        <translation>controllo direzionale</translation>
    </message>
    <message>
        <source>short-term diffusion coefficient</source>
        <translation>coefficiente di diffusione a breve termine</translation>
    </message>
    <message>
        <source>long-term diffusion coefficient</source>
        <translation>coefficiente di diffusione a lungo termine</translation>
    </message>
    <message>
        <source>critical time (diffusion)</source>
        <translation>tempo critico (diffusione)</translation>
    </message>
    <message>
        <source>critical mean square displacement</source>
        <translation>spostamento quadratico medio critico</translation>
    </message>
    <message>
        <source>short-term scaling exponent</source>
        <translation>esponente di scala a breve termine</translation>
    </message>
    <message>
        <source>long-term scaling exponent</source>
        <translation>esponente di scala a lungo termine</translation>
    </message>
    <message>
        <source>RMS acceleration</source>
        <translation>accelerazione RMS</translation>
    </message>
    <message>
        <source>jerk</source>
        <translation>jerk</translation>
    </message>
    <message>
        <source>RMS sway angle</source>
        <translation>angolo di oscillazione RMS</translation>
    </message>
    <message>
        <source>sway angle range</source>
        <translation>escursione dell'angolo di oscillazione</translation>
    </message>
    <message>
        <source>pendulum filter</source>
        <translation>filtro del pendolo</translation>
    </message>
    <message>
        <source>zero-point integration</source>
        <translation>integrazione ai punti zero</translation>
    </message>
    <message>
        <source>instantaneous</source>
        <translation>istantaneo</translation>
    </message>
    <message>
        <source>low-pass COP</source>
        <translation>COP filtrato passa-basso</translation>
    </message>
    <message>
        <source>trunk IMU</source>
        <translation>IMU al tronco</translation>
    </message>
    <message>
        <source>Forward</source>
        <translation>Avanti</translation>
    </message>
    <message>
        <source>Forward right</source>
        <translation>Avanti a destra</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>Destra</translation>
    </message>
    <message>
        <source>Backward right</source>
        <translation>Indietro a destra</translation>
    </message>
    <message>
        <source>Backward</source>
        <translation>Indietro</translation>
    </message>
    <message>
        <source>Backward left</source>
        <translation>Indietro a sinistra</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>Sinistra</translation>
    </message>
    <message>
        <source>Forward left</source>
        <translation>Avanti a sinistra</translation>
    </message>
    <message>
        <source>mean position</source>
        <translation>posizione media</translation>
    </message>
    <message>
        <source>maximal distance</source>
        <translation>distanza massima</translation>
    </message>
    <message>
        <source>range ratio (ML/AP)</source>
        <translation>rapporto delle escursioni (ML/AP)</translation>
    </message>
    <message>
        <source>planar deviation</source>
        <translation>deviazione planare</translation>
    </message>
    <message>
        <source>sway direction coefficient</source>
        <translation>coefficiente di direzione dell'oscillazione</translation>
    </message>
    <message>
        <source>principal sway direction (from AP)</source>
        <translation>direzione principale dell'oscillazione (da AP)</translation>
    </message>
    <message>
        <source>phase plane parameter</source>
        <translation>parametro del piano delle fasi</translation>
    </message>
    <message>
        <source>velocity zero crossings</source>
        <translation>passaggi per lo zero della velocità</translation>
    </message>
    <message>
        <source>mean positive velocity peak</source>
        <translation>picco medio di velocità positiva</translation>
    </message>
    <message>
        <source>mean negative velocity peak</source>
        <translation>picco medio di velocità negativa</translation>
    </message>
    <message>
        <source>mean velocity peak</source>
        <translation>picco medio di velocità</translation>
    </message>
    <message>
        <source>sway density, mean peak</source>
        <translation>densità di oscillazione, picco medio</translation>
    </message>
    <message>
        <source>sway density, mean distance between peaks</source>
        <translation>densità di oscillazione, distanza media tra i picchi</translation>
    </message>
    <message>
        <source>length over area (LFS)</source>
        <translation>lunghezza su area (LFS)</translation>
    </message>
    <message>
        <source>frequency mode</source>
        <translation>moda della frequenza</translation>
    </message>
    <message>
        <source>power below 0.5 Hz</source>
        <translation>potenza sotto 0,5 Hz</translation>
    </message>
    <message>
        <source>power 0.5–2 Hz</source>
        <translation>potenza 0,5–2 Hz</translation>
    </message>
    <message>
        <source>power above 2 Hz</source>
        <translation>potenza sopra 2 Hz</translation>
    </message>
    <message>
        <source>frequency quotient (2–5 / 0–2 Hz)</source>
        <translation>quoziente di frequenza (2–5 / 0–2 Hz)</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>the conventions differ from preset %1</source>
        <translation>le convenzioni differiscono dal preset %1</translation>
    </message>
    <message>
        <source>not compared: the trial was analysed with other conventions than the norms (%1 preset): %2</source>
        <translation>non confrontato: la prova è stata analizzata con convenzioni diverse da quelle dei valori normativi (preset %1): %2</translation>
    </message>
    <message>
        <source>no age group of %1 for age %2</source>
        <translation>nessuna fascia d'età di %1 per l'età %2</translation>
    </message>
    <message>
        <source>%1 has no norm for %2 in condition %3</source>
        <translation>%1 non ha valori normativi per %2 nella condizione %3</translation>
    </message>
    <message>
        <source>Name is required.</source>
        <translation>Il nome è obbligatorio.</translation>
    </message>
    <message>
        <source>Medical record number (MRN) is required.</source>
        <translation>Il numero di cartella clinica (MRN) è obbligatorio.</translation>
    </message>
    <message>
        <source>Birth date %1 is in the future.</source>
        <translation>La data di nascita %1 è nel futuro.</translation>
    </message>
    <message>
        <source>Birth date %1 gives an age over 120 years.</source>
        <translation>La data di nascita %1 dà un'età superiore a 120 anni.</translation>
    </message>
    <message>
        <source>Height must be between 50 and 250 cm (got %1).</source>
        <translation>L'altezza deve essere tra 50 e 250 cm (inserito %1).</translation>
    </message>
    <message>
        <source>Mass must be between 10 and 300 kg (got %1).</source>
        <translation>La massa deve essere tra 10 e 300 kg (inserito %1).</translation>
    </message>
    <message>
        <source>add patient %1</source>
        <translation>aggiunta paziente %1</translation>
    </message>
    <message>
        <source>edit patient %1</source>
        <translation>modifica paziente %1</translation>
    </message>
    <message>
        <source>delete patient %1</source>
        <translation>eliminazione paziente %1</translation>
    </message>
    <message>
        <source>95 % ellipse (%1)</source>
        <translation>ellisse al 95 % (%1)</translation>
    </message>
    <message>
        <source>time [s]</source>
        <translation>tempo [s]</translation>
    </message>
    <message>
        <source>AP [%1], mean removed</source>
        <translation>AP [%1], media sottratta</translation>
    </message>
    <message>
        <source>ML [%1], mean removed</source>
        <translation>ML [%1], media sottratta</translation>
    </message>
    <message>
        <source>COP (thin), COM %1 (thick)</source>
        <translation>COP (sottile), COM %1 (spesso)</translation>
    </message>
    <message>
        <source>COP</source>
        <translation>COP</translation>
    </message>
    <message>
        <source>Patient %1</source>
        <translation>Paziente %1</translation>
    </message>
    <message>
        <source>%1, trial %2: rejected in review (%3); not used.</source>
        <translation>%1, prova %2: scartata in revisione (%3); non usata.</translation>
    </message>
    <message>
        <source>%1: the trial file cannot be read (%2); not used.</source>
        <translation>%1: il file della prova non si può leggere (%2); non usato.</translation>
    </message>
    <message>
        <source>%1, trial %2: %3</source>
        <translation>%1, prova %2: %3</translation>
    </message>
    <message>
        <source>%1, trial %2: %3 (%4 s recorded); not used in the medians.</source>
        <translation>%1, prova %2: %3 (%4 s registrati); non usata nelle mediane.</translation>
    </message>
    <message>
        <source>Posturography report</source>
        <translation>Referto posturografico</translation>
    </message>
    <message>
        <source>&lt;tr&gt;&lt;td&gt;&lt;b&gt;Patient&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%1&lt;/td&gt;&lt;td&gt;&lt;b&gt;Test date&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%2&lt;/td&gt;&lt;/tr&gt;</source>
        <translation>&lt;tr&gt;&lt;td&gt;&lt;b&gt;Paziente&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%1&lt;/td&gt;&lt;td&gt;&lt;b&gt;Data dell'esame&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%2&lt;/td&gt;&lt;/tr&gt;</translation>
    </message>
    <message>
        <source>&lt;tr&gt;&lt;td&gt;&lt;b&gt;Height&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%1 cm&lt;/td&gt;&lt;td&gt;&lt;b&gt;Mass&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%2 kg&lt;/td&gt;&lt;/tr&gt;</source>
        <translation>&lt;tr&gt;&lt;td&gt;&lt;b&gt;Altezza&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%1 cm&lt;/td&gt;&lt;td&gt;&lt;b&gt;Massa&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%2 kg&lt;/td&gt;&lt;/tr&gt;</translation>
    </message>
    <message>
        <source>&lt;tr style='background:#e8eef7'&gt;&lt;th align='left'&gt;Measure&lt;/th&gt;&lt;th align='right'&gt;Value&lt;/th&gt;&lt;th align='left'&gt;Unit&lt;/th&gt;&lt;th align='left'&gt;Norm (mean ± SD)&lt;/th&gt;&lt;th align='right'&gt;z&lt;/th&gt;&lt;th align='left'&gt;Percentile band&lt;/th&gt;&lt;/tr&gt;</source>
        <translation>&lt;tr style='background:#e8eef7'&gt;&lt;th align='left'&gt;Misura&lt;/th&gt;&lt;th align='right'&gt;Valore&lt;/th&gt;&lt;th align='left'&gt;Unità&lt;/th&gt;&lt;th align='left'&gt;Norma (media ± DS)&lt;/th&gt;&lt;th align='right'&gt;z&lt;/th&gt;&lt;th align='left'&gt;Fascia di percentile&lt;/th&gt;&lt;/tr&gt;</translation>
    </message>
    <message>
        <source>n/a: %1</source>
        <translation>n.d.: %1</translation>
    </message>
    <message>
        <source>&lt;p&gt;No quality flags.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Nessuna segnalazione di qualità.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation>Pagina %1 di %2</translation>
    </message>
    <message>
        <source>Posturography report — %1</source>
        <translation>Referto posturografico — %1</translation>
    </message>
    <message numerus="yes">
        <source>MDC95 = 1.96·√2·SEM (Weir 2005), SEM from this patient's repeated trials within visits (%n degree(s) of freedom)</source>
        <translation>
            <numerusform>MDC95 = 1,96·√2·SEM (Weir 2005), SEM dalle prove ripetute di questo paziente nelle visite (%n grado/i di libertà)</numerusform><numerusform>MDC95 = 1,96·√2·SEM (Weir 2005), SEM dalle prove ripetute di questo paziente nelle visite (%n grado/i di libertà)</numerusform></translation>
    </message>
    <message>
        <source>No MDC: it needs repeated trials within a visit (no published MDC for these conventions is shipped).</source>
        <translation>Nessuna MDC: servono prove ripetute nella stessa visita (non è fornita una MDC pubblicata per queste convenzioni).</translation>
    </message>
    <message>
        <source>young adults</source>
        <translation>giovani adulti</translation>
    </message>
    <message>
        <source>older adults</source>
        <translation>adulti anziani</translation>
    </message>
    <message>
        <source>%1, trial %2: %3 (%4)</source>
        <translation>%1, prova %2: %3 (%4)</translation>
    </message>
    <message numerus="yes">
        <source>Importing %n recording(s)…</source>
        <translation>
            <numerusform>Importazione di %n registrazione/i…</numerusform><numerusform>Importazione di %n registrazione/i…</numerusform></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annulla</translation>
    </message>
    <message numerus="yes">
        <source>Import cancelled: %n file(s) not imported.</source>
        <translation>
            <numerusform>Importazione annullata: %n file non importato/i.</numerusform><numerusform>Importazione annullata: %n file non importato/i.</numerusform></translation>
    </message>
    <message>
        <source>Reading %1…</source>
        <translation>Lettura di %1…</translation>
    </message>
    <message>
        <source>Re-analysing the study…</source>
        <translation>Rianalisi dello studio…</translation>
    </message>
    <message>
        <source>Re-analysing trial %1 of %2…</source>
        <translation>Rianalisi della prova %1 di %2…</translation>
    </message>
    <message>
        <source>within norms</source>
        <translation>nella norma</translation>
    </message>
    <message>
        <source>log-normal from mean ± SD</source>
        <translation>log-normale da media ± DS</translation>
    </message>
    <message>
        <source>borderline</source>
        <translation>al limite</translation>
    </message>
    <message>
        <source>above norms</source>
        <translation>sopra la norma</translation>
    </message>
    <message>
        <source>below norms</source>
        <translation>sotto la norma</translation>
    </message>
    <message>
        <source>the norm subjects' percentiles</source>
        <translation>i percentili dei soggetti normativi</translation>
    </message>
    <message>
        <source>%1 years</source>
        <translation>%1 anni</translation>
    </message>
    <message>
        <source>&lt;tr&gt;&lt;td&gt;&lt;b&gt;Age&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%1&lt;/td&gt;&lt;td&gt;&lt;b&gt;Examiner&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%2&lt;/td&gt;&lt;/tr&gt;</source>
        <translation>&lt;tr&gt;&lt;td&gt;&lt;b&gt;Età&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%1&lt;/td&gt;&lt;td&gt;&lt;b&gt;Esaminatore&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%2&lt;/td&gt;&lt;/tr&gt;</translation>
    </message>
    <message>
        <source>&lt;tr&gt;&lt;td&gt;&lt;b&gt;MRN&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%1&lt;/td&gt;&lt;td&gt;&lt;b&gt;Examiner&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%2&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Born&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%3&lt;/td&gt;&lt;td&gt;&lt;b&gt;Sex&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%4&lt;/td&gt;&lt;/tr&gt;</source>
        <translation>&lt;tr&gt;&lt;td&gt;&lt;b&gt;N. cartella&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%1&lt;/td&gt;&lt;td&gt;&lt;b&gt;Esaminatore&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%2&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Nato/a&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%3&lt;/td&gt;&lt;td&gt;&lt;b&gt;Sesso&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%4&lt;/td&gt;&lt;/tr&gt;</translation>
    </message>
    <message>
        <source>female</source>
        <translation>femmina</translation>
    </message>
    <message>
        <source>male</source>
        <translation>maschio</translation>
    </message>
    <message>
        <source>&lt;tr&gt;&lt;td&gt;&lt;b&gt;Tests&lt;/b&gt;&lt;/td&gt;&lt;td colspan='3'&gt;%1&lt;/td&gt;&lt;/tr&gt;</source>
        <translation>&lt;tr&gt;&lt;td&gt;&lt;b&gt;Test&lt;/b&gt;&lt;/td&gt;&lt;td colspan='3'&gt;%1&lt;/td&gt;&lt;/tr&gt;</translation>
    </message>
    <message>
        <source>The visit at a glance</source>
        <translation>La visita in sintesi</translation>
    </message>
    <message>
        <source>&lt;p style='font-size:7pt'&gt;Each measure on its norm's percentile scale (%1, the patient's age group): green within norms (to the 75th percentile), amber borderline (75th–95th), red above norms (beyond the 95th); larger values mean more sway.&lt;/p&gt;</source>
        <translation>&lt;p style='font-size:7pt'&gt;Ogni misura sulla scala dei percentili della sua norma (%1, fascia d'età del paziente): verde nella norma (fino al 75° percentile), ambra al limite (75°–95°), rosso sopra la norma (oltre il 95°); valori più grandi indicano più oscillazione.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;No measure of this visit could be compared with the norms.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Nessuna misura di questa visita ha potuto essere confrontata con le norme.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;Limits of stability (trial %1): reaction time %2 s, movement velocity %3 °/s, endpoint excursion %4 %, maximum excursion %5 %, directional control %6 % (means over the eight directions).&lt;/p&gt;</source>
        <translation>&lt;p&gt;Limiti di stabilità (prova %1): tempo di reazione %2 s, velocità del movimento %3 °/s, escursione finale %4 %, escursione massima %5 %, controllo direzionale %6 % (medie sulle otto direzioni).&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Interpretation&lt;/b&gt;&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Interpretazione&lt;/b&gt;&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;&amp;nbsp;&lt;/p&gt;&lt;table width='100%'&gt;&lt;tr&gt;&lt;td&gt;Examiner: %1&lt;/td&gt;&lt;td&gt;Signature: ______________________&lt;/td&gt;&lt;td align='right'&gt;Date: ____________&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</source>
        <translation>&lt;p&gt;&amp;nbsp;&lt;/p&gt;&lt;table width='100%'&gt;&lt;tr&gt;&lt;td&gt;Esaminatore: %1&lt;/td&gt;&lt;td&gt;Firma: ______________________&lt;/td&gt;&lt;td align='right'&gt;Data: ____________&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</translation>
    </message>
    <message numerus="yes">
        <source>&lt;p&gt;%n trial(s); values are the median of the trials, as in the norms.&lt;/p&gt;</source>
        <translation>
            <numerusform>&lt;p&gt;%n prova/e; i valori sono la mediana delle prove, come nelle norme.&lt;/p&gt;</numerusform><numerusform>&lt;p&gt;%n prova/e; i valori sono la mediana delle prove, come nelle norme.&lt;/p&gt;</numerusform></translation>
    </message>
    <message>
        <source>&lt;p style='font-size:7pt'&gt;Norms: %1, %2. Bands: within norms to the 75th percentile, borderline to the 95th, above norms beyond it.&lt;/p&gt;</source>
        <translation>&lt;p style='font-size:7pt'&gt;Norme: %1, %2. Fasce: nella norma fino al 75° percentile, al limite fino al 95°, sopra la norma oltre.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Limits of stability, trial %1</source>
        <translation>Limiti di stabilità, prova %1</translation>
    </message>
    <message>
        <source>&lt;tr style='background:#e8eef7'&gt;&lt;th align='left'&gt;Direction&lt;/th&gt;&lt;th&gt;Reaction time [s]&lt;/th&gt;&lt;th&gt;Movement velocity [°/s]&lt;/th&gt;&lt;th&gt;Endpoint excursion [%]&lt;/th&gt;&lt;th&gt;Maximum excursion [%]&lt;/th&gt;&lt;th&gt;Directional control [%]&lt;/th&gt;&lt;/tr&gt;</source>
        <translation>&lt;tr style='background:#e8eef7'&gt;&lt;th align='left'&gt;Direzione&lt;/th&gt;&lt;th&gt;Tempo di reazione [s]&lt;/th&gt;&lt;th&gt;Velocità del movimento [°/s]&lt;/th&gt;&lt;th&gt;Escursione finale [%]&lt;/th&gt;&lt;th&gt;Escursione massima [%]&lt;/th&gt;&lt;th&gt;Controllo direzionale [%]&lt;/th&gt;&lt;/tr&gt;</translation>
    </message>
    <message>
        <source>&lt;tr style='font-weight:bold'&gt;&lt;td&gt;Composite (mean)&lt;/td&gt;&lt;td align='right'&gt;%1&lt;/td&gt;&lt;td align='right'&gt;%2&lt;/td&gt;&lt;td align='right'&gt;%3&lt;/td&gt;&lt;td align='right'&gt;%4&lt;/td&gt;&lt;td align='right'&gt;%5&lt;/td&gt;&lt;/tr&gt;</source>
        <translation>&lt;tr style='font-weight:bold'&gt;&lt;td&gt;Composito (media)&lt;/td&gt;&lt;td align='right'&gt;%1&lt;/td&gt;&lt;td align='right'&gt;%2&lt;/td&gt;&lt;td align='right'&gt;%3&lt;/td&gt;&lt;td align='right'&gt;%4&lt;/td&gt;&lt;td align='right'&gt;%5&lt;/td&gt;&lt;/tr&gt;</translation>
    </message>
    <message>
        <source>&lt;p style='font-size:7pt'&gt;Targets at the theoretical limits of stability (8° anterior, 4.5° posterior, 8° to each side; Nashner 1993); NeuroCom definitions of the measures.&lt;/p&gt;</source>
        <translation>&lt;p style='font-size:7pt'&gt;Bersagli ai limiti teorici di stabilità (8° anteriore, 4,5° posteriore, 8° per lato; Nashner 1993); definizioni NeuroCom delle misure.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Trials without a condition</source>
        <translation>Prove senza condizione</translation>
    </message>
    <message>
        <source>Quality</source>
        <translation>Qualità</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Metodo</translation>
    </message>
    <message>
        <source>&lt;p&gt;COP from the force plate; COM by the inverted-pendulum filter; measures after Prieto et al. (1996) and Santos &amp;amp; Duarte (2016). Norms: %1. Percentiles from the norm subjects' own percentiles where the table has them (linear between them), else from a log-normal distribution with the table's mean and SD.&lt;/p&gt;&lt;p style='font-size:7pt'&gt;Conventions: %2&lt;/p&gt;</source>
        <translation>&lt;p&gt;COP dalla pedana di forza; COM con il filtro del pendolo inverso; misure secondo Prieto et al. (1996) e Santos &amp;amp; Duarte (2016). Norme: %1. Percentili dai percentili dei soggetti normativi dove la tabella li riporta (lineari fra essi), altrimenti da una distribuzione log-normale con media e DS della tabella.&lt;/p&gt;&lt;p style='font-size:7pt'&gt;Convenzioni: %2&lt;/p&gt;</translation>
    </message>
    <message>
        <source>SwayLab %1 · %2 · %3 · preset %4 · COM %5 · %6</source>
        <translation>SwayLab %1 · %2 · %3 · preset %4 · COM %5 · %6</translation>
    </message>
    <message>
        <source>%1 %2 (%3): no condition, not compared with the norms</source>
        <translation>%1 %2 (%3): nessuna condizione, non confrontata con le norme</translation>
    </message>
    <message>
        <source>ML [%1], mean removed (right +)</source>
        <translation>ML [%1], media rimossa (destra +)</translation>
    </message>
    <message>
        <source>AP [%1], mean removed (anterior +)</source>
        <translation>AP [%1], media rimossa (anteriore +)</translation>
    </message>
    <message>
        <source>ML [°] (right +)</source>
        <translation>ML [°] (destra +)</translation>
    </message>
    <message>
        <source>AP [°] (anterior +)</source>
        <translation>AP [°] (anteriore +)</translation>
    </message>
    <message>
        <source>Birth date is required (e.g. %1).</source>
        <translation>La data di nascita è obbligatoria (es. %1).</translation>
    </message>
    <message>
        <source>Birth date "%1" is not a date; write it as %2 or 1961-04-23.</source>
        <translation>La data di nascita "%1" non è una data; la scriva come %2 o 1961-04-23.</translation>
    </message>
    <message>
        <source>day %1 since the first visit</source>
        <translation>giorno %1 dalla prima visita</translation>
    </message>
</context>
<context>
    <name>Quality</name>
    <message>
        <source>no samples</source>
        <translation>nessun campione</translation>
    </message>
    <message>
        <source>no sample rate</source>
        <translation>frequenza di campionamento assente</translation>
    </message>
    <message>
        <source>channels differ in length</source>
        <translation>i canali hanno lunghezze diverse</translation>
    </message>
    <message>
        <source>%1 sample(s) with NaN or infinite values (masked)</source>
        <translation>%1 campione/i con valori NaN o infiniti (mascherati)</translation>
    </message>
    <message>
        <source>%1 row(s) where every channel is exactly zero (dropped packets, masked)</source>
        <translation>%1 riga/e con tutti i canali esattamente a zero (pacchetti persi, mascherate)</translation>
    </message>
    <message>
        <source>%1 sample(s) pinned at a channel's extreme value (amplifier saturation?)</source>
        <translation>%1 campione/i bloccati al valore estremo di un canale (saturazione dell'amplificatore?)</translation>
    </message>
    <message>
        <source>%1 sample(s) with vertical force below %2 N (off the plate or stepping; COP masked)</source>
        <translation>%1 campione/i con forza verticale sotto %2 N (fuori dalla pedana o passo; COP mascherato)</translation>
    </message>
    <message>
        <source>%1 masked sample(s) in gaps &lt;= %2 s linearly interpolated</source>
        <translation>%1 campione/i mascherati in lacune ≤ %2 s interpolati linearmente</translation>
    </message>
    <message>
        <source>no valid sample</source>
        <translation>nessun campione valido</translation>
    </message>
    <message>
        <source>analysis restricted to the longest valid stretch %1–%2 s</source>
        <translation>analisi limitata al tratto valido più lungo, %1–%2 s</translation>
    </message>
    <message>
        <source>nothing left after trimming</source>
        <translation>non resta nulla dopo il taglio degli estremi</translation>
    </message>
    <message>
        <source>analysed part lasts %1 s: some measures are null</source>
        <translation>la parte analizzata dura %1 s: alcune misure sono nulle</translation>
    </message>
    <message>
        <source>IMU mounting tilt corrected: %1° forward, %2° right</source>
        <translation>inclinazione di montaggio dell'IMU corretta: %1° in avanti, %2° a destra</translation>
    </message>
    <message>
        <source>IMU not analysed: %1</source>
        <translation>IMU non analizzata: %1</translation>
    </message>
    <message>
        <source>horizontal force offset removed before the force-based COM estimates: %1 N ap, %2 N ml (the mean reaction force over the analysed part)</source>
        <translation>offset della forza orizzontale rimosso prima delle stime del COM basate sulle forze: %1 N AP, %2 N ML (la forza di reazione media sulla parte analizzata)</translation>
    </message>
    <message>
        <source>%1 COM sample(s) at the edges are less reliable (%2)</source>
        <translation>%1 campione/i del COM ai bordi sono meno affidabili (%2)</translation>
    </message>
    <message>
        <source>COM %1 implausible: its %2 range %3 mm is more than twice the COP's (%4 mm); the integrated horizontal force drifted</source>
        <translation>COM %1 non plausibile: la sua escursione %2 di %3 mm supera il doppio di quella del COP (%4 mm); la forza orizzontale integrata è andata alla deriva</translation>
    </message>
    <message>
        <source>COM %1 implausible: its %2 range %3 mm is more than twice the COP's (%4 mm); the integrated horizontal force drifted (--force-offset mean removes an offset)</source>
        <translation>COM %1 non plausibile: la sua escursione %2 di %3 mm supera il doppio di quella del COP (%4 mm); la forza orizzontale integrata è andata alla deriva (--force-offset mean rimuove un offset)</translation>
    </message>
    <message>
        <source>%1 duplicate or backward time stamp(s); samples taken as uniform at the nominal rate</source>
        <translation>%1 marca/e temporali duplicate o all'indietro; campioni considerati uniformi alla frequenza nominale</translation>
    </message>
    <message>
        <source>%1 sampling interval(s) off the nominal 1/fs by more than 10 %</source>
        <translation>%1 intervallo/i di campionamento discosti di oltre il 10 % da 1/fs nominale</translation>
    </message>
    <message>
        <source>--lowpass %1 Hz must be below 0.45·fs = %2 Hz</source>
        <translation>il filtro --lowpass a %1 Hz deve stare sotto 0,45·fs = %2 Hz</translation>
    </message>
    <message>
        <source>no force-plate or COP data in this recording</source>
        <translation>nessun dato di pedana o di COP in questa registrazione</translation>
    </message>
    <message>
        <source>no valid sample (no load on the plate, or all values invalid)</source>
        <translation>nessun campione valido (nessun carico sulla pedana, o tutti i valori non validi)</translation>
    </message>
    <message>
        <source>trial too short for --trim %1 s</source>
        <translation>prova troppo breve per --trim %1 s</translation>
    </message>
    <message>
        <source>trial too short</source>
        <translation>prova troppo breve</translation>
    </message>
    <message>
        <source>trial too short: %1 s &lt; %2 s</source>
        <translation>prova troppo breve: %1 s &lt; %2 s</translation>
    </message>
    <message>
        <source>trial too short for a spectrum: %1 s &lt; %2 s</source>
        <translation>prova troppo breve per uno spettro: %1 s &lt; %2 s</translation>
    </message>
    <message>
        <source>trial too short for diffusion analysis: %1 s &lt; %2 s</source>
        <translation>prova troppo breve per l'analisi di diffusione: %1 s &lt; %2 s</translation>
    </message>
    <message>
        <source>IMU trial too short: %1 s</source>
        <translation>prova IMU troppo breve: %1 s</translation>
    </message>
    <message>
        <source>body height unknown: give --height-cm</source>
        <translation>statura sconosciuta: indicare --height-cm</translation>
    </message>
    <message>
        <source>COM method %1 needs an IMU</source>
        <translation>il metodo COM %1 richiede una IMU</translation>
    </message>
    <message>
        <source>COM method %1 needs horizontal forces and body mass</source>
        <translation>il metodo COM %1 richiede le forze orizzontali e la massa corporea</translation>
    </message>
    <message>
        <source>not finite</source>
        <translation>non finito</translation>
    </message>
    <message>
        <source>zero mean distance (constant signal)</source>
        <translation>distanza media nulla (segnale costante)</translation>
    </message>
    <message>
        <source>degenerate path (constant signal)</source>
        <translation>percorso degenere (segnale costante)</translation>
    </message>
    <message>
        <source>constant signal: no spectrum</source>
        <translation>segnale costante: nessuno spettro</translation>
    </message>
    <message>
        <source>no power in the band (constant signal)</source>
        <translation>nessuna potenza nella banda (segnale costante)</translation>
    </message>
    <message>
        <source>no spectrum</source>
        <translation>nessuno spettro</translation>
    </message>
    <message>
        <source>non-finite COM</source>
        <translation>COM non finito</translation>
    </message>
    <message>
        <source>degenerate diffusion plot (constant signal or too few lags)</source>
        <translation>diagramma di diffusione degenere (segnale costante o troppo pochi ritardi)</translation>
    </message>
    <message>
        <source>no cue for this direction</source>
        <translation>nessuno stimolo per questa direzione</translation>
    </message>
    <message>
        <source>recording too short or without a sample rate</source>
        <translation>registrazione troppo breve o senza frequenza di campionamento</translation>
    </message>
    <message>
        <source>cue outside the recording</source>
        <translation>stimolo fuori dalla registrazione</translation>
    </message>
    <message>
        <source>no movement toward the target within the window</source>
        <translation>nessun movimento verso il bersaglio entro la finestra</translation>
    </message>
    <message>
        <source>the first movement did not approach the target</source>
        <translation>il primo movimento non si è avvicinato al bersaglio</translation>
    </message>
    <message>
        <source>IMU: too few samples or no sample rate</source>
        <translation>IMU: troppo pochi campioni o frequenza di campionamento mancante</translation>
    </message>
    <message>
        <source>IMU: accelerometer channels differ in length</source>
        <translation>IMU: i canali dell'accelerometro hanno lunghezze diverse</translation>
    </message>
    <message>
        <source>IMU: gyroscope channels differ in length</source>
        <translation>IMU: i canali del giroscopio hanno lunghezze diverse</translation>
    </message>
    <message>
        <source>IMU: sensor height must be &gt; 0.1 m</source>
        <translation>IMU: l'altezza del sensore deve essere &gt; 0,1 m</translation>
    </message>
    <message>
        <source>IMU: mean acceleration %1 m/s² is far from gravity (sensor not static, or not in m/s²)</source>
        <translation>IMU: accelerazione media %1 m/s² lontana dalla gravità (sensore non fermo, o non in m/s²)</translation>
    </message>
    <message>
        <source>height %1 m is outside 0.5–2.5 m</source>
        <translation>altezza %1 m fuori da 0,5–2,5 m</translation>
    </message>
    <message>
        <source>mass %1 kg is outside 10–300 kg</source>
        <translation>massa %1 kg fuori da 10–300 kg</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1–%2 s</source>
        <translation>%1–%2 s</translation>
    </message>
    <message>
        <source>⚠ %1</source>
        <translation>⚠ %1</translation>
    </message>
    <message>
        <source>left out: %1</source>
        <translation>esclusi: %1</translation>
    </message>
    <message>
        <source>at %1</source>
        <translation>a %1</translation>
    </message>
    <message>
        <source>⚠ %1 (%2)</source>
        <translation>⚠ %1 (%2)</translation>
    </message>
    <message>
        <source>fits do not intersect within the lag range</source>
        <translation>le rette non si incrociano entro l'intervallo dei ritardi</translation>
    </message>
    <message>
        <source>truncated file: %1 of the %2 frames its header announces are there; the recording is analysed up to where it stops</source>
        <translation>file troncato: ci sono %1 dei %2 fotogrammi annunciati dalla sua intestazione; la registrazione è analizzata fino al punto in cui si interrompe</translation>
    </message>
    <message>
        <source>%1 samples on irregular time stamps (median rate %2 Hz) resampled to %3 Hz by linear interpolation on the stamps; %4 grid point(s) in gaps left missing</source>
        <translation>%1 campioni su istanti irregolari (frequenza mediana %2 Hz) ricampionati a %3 Hz per interpolazione lineare sugli istanti; %4 punto/i della griglia nelle lacune lasciati mancanti</translation>
    </message>
    <message>
        <source>IMU placed on the plate's time by the time stamps: it starts %1 s after the plate (negative: before)</source>
        <translation>IMU collocata sul tempo della pedana dagli istanti di campionamento: inizia %1 s dopo la pedana (negativo: prima)</translation>
    </message>
    <message>
        <source>the IMU covers %1 s of the %2 s analysed: its measures are from those seconds, and the IMU COM is held outside them</source>
        <translation>l'IMU copre %1 s dei %2 s analizzati: le sue misure vengono da quei secondi, e il COM dall'IMU è mantenuto costante fuori da essi</translation>
    </message>
    <message>
        <source>%1 sample(s) lost on the device's link in %2 gap(s); the time axis keeps the gaps</source>
        <translation>%1 campione/i persi sul collegamento del dispositivo in %2 interruzione/i; l'asse dei tempi conserva le interruzioni</translation>
    </message>
    <message>
        <source>%1 line(s) from the device dropped: %2 with a wrong checksum, %3 not protocol lines</source>
        <translation>%1 riga/e del dispositivo scartate: %2 con checksum errato, %3 non righe del protocollo</translation>
    </message>
    <message>
        <source>%1 sample(s) from the device came late or twice (dropped)</source>
        <translation>%1 campione/i del dispositivo arrivati in ritardo o due volte (scartati)</translation>
    </message>
    <message>
        <source>the recording ended early: %1</source>
        <translation>la registrazione è terminata in anticipo: %1</translation>
    </message>
    <message>
        <source>not computed for this recording</source>
        <translation>non calcolata per questa registrazione</translation>
    </message>
    <message>
        <source>resampled to %1 Hz by SWARII (Audiffren &amp; Contal 2016): %2 sample(s) dropped as artefacts, %3 empty window(s) interpolated, the first sample at %4 s</source>
        <translation>ricampionato a %1 Hz con SWARII (Audiffren &amp; Contal 2016): %2 campioni scartati come artefatti, %3 finestre vuote interpolate, il primo campione a %4 s</translation>
    </message>
</context>
<context>
    <name>Report</name>
    <message>
        <source>Eyes open, firm surface</source>
        <translation>Occhi aperti, superficie rigida</translation>
    </message>
    <message>
        <source>Eyes closed, firm surface</source>
        <translation>Occhi chiusi, superficie rigida</translation>
    </message>
    <message>
        <source>Eyes open, foam surface</source>
        <translation>Occhi aperti, gommapiuma</translation>
    </message>
    <message>
        <source>Eyes closed, foam surface</source>
        <translation>Occhi chiusi, gommapiuma</translation>
    </message>
    <message>
        <source>Tandem stance, eyes open</source>
        <translation>Stazione in tandem, occhi aperti</translation>
    </message>
    <message>
        <source>Single-leg stance, left</source>
        <translation>Stazione monopodalica, sinistra</translation>
    </message>
    <message>
        <source>Single-leg stance, right</source>
        <translation>Stazione monopodalica, destra</translation>
    </message>
    <message>
        <source>Limits of stability</source>
        <translation>Limiti di stabilità</translation>
    </message>
    <message>
        <source>No condition</source>
        <translation>Nessuna condizione</translation>
    </message>
</context>
<context>
    <name>Review</name>
    <message>
        <source>complete</source>
        <translation>completa</translation>
    </message>
    <message>
        <source>aborted</source>
        <translation>interrotta</translation>
    </message>
    <message>
        <source>recovered after a crash</source>
        <translation>recuperata dopo un arresto anomalo</translation>
    </message>
    <message>
        <source>flagged</source>
        <translation>segnalata</translation>
    </message>
    <message>
        <source>pending</source>
        <translation>da rivedere</translation>
    </message>
    <message>
        <source>accepted</source>
        <translation>accettata</translation>
    </message>
    <message>
        <source>rejected</source>
        <translation>scartata</translation>
    </message>
    <message>
        <source>imported</source>
        <translation>importata</translation>
    </message>
    <message>
        <source>prediction</source>
        <translation>predizione</translation>
    </message>
    <message>
        <source>confidence</source>
        <translation>confidenza</translation>
    </message>
    <message>
        <source>χ²</source>
        <translation>χ²</translation>
    </message>
    <message>
        <source>incomplete</source>
        <translation>incompleta</translation>
    </message>
    <message>
        <source>not computed</source>
        <translation>non calcolata</translation>
    </message>
    <message>
        <source>no protocol</source>
        <translation>nessun protocollo</translation>
    </message>
</context>
<context>
    <name>swaylab::AcquisitionSession</name>
    <message>
        <source>Plate tared over %1 samples (vertical offset %2 N).</source>
        <translation>Pedana azzerata su %1 campioni (offset verticale %2 N).</translation>
    </message>
</context>
<context>
    <name>swaylab::DeviceChooser</name>
    <message>
        <source>Device</source>
        <translation>Dispositivo</translation>
    </message>
    <message>
        <source>Recordings (*.h5 *.c3d *.C3D *.csv *.tsv *.txt);;All files (*)</source>
        <translation>Registrazioni (*.h5 *.c3d *.C3D *.csv *.tsv *.txt);;Tutti i file (*)</translation>
    </message>
    <message>
        <source>%1:</source>
        <translation>%1:</translation>
    </message>
    <message>
        <source>None found on this computer. %1:</source>
        <translation>Nessuno trovato su questo computer. %1:</translation>
    </message>
</context>
<context>
    <name>swaylab::FirstRunDialog</name>
    <message>
        <source>Welcome to SwayLab</source>
        <translation>Benvenuti in SwayLab</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Welcome to SwayLab&lt;/h3&gt;&lt;p&gt;SwayLab keeps patients, visits and trials in a &lt;b&gt;study&lt;/b&gt;: a folder holding the patient registry (&lt;tt&gt;study.sqlite&lt;/tt&gt;) and one HDF5 file per trial. Choose a new, empty folder to create a study, or an existing study folder to open it.&lt;/p&gt;&lt;p&gt;Studies can be backed up by copying the folder while SwayLab is closed.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Benvenuti in SwayLab&lt;/h3&gt;&lt;p&gt;SwayLab conserva pazienti, visite e prove in uno &lt;b&gt;studio&lt;/b&gt;: una cartella con l'anagrafica dei pazienti (&lt;tt&gt;study.sqlite&lt;/tt&gt;) e un file HDF5 per prova. Scegliere una cartella nuova e vuota per creare uno studio, o la cartella di uno studio esistente per aprirlo.&lt;/p&gt;&lt;p&gt;Per il backup di uno studio basta copiarne la cartella a SwayLab chiuso.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Study folder</source>
        <translation>Cartella dello studio</translation>
    </message>
    <message>
        <source>&amp;Browse…</source>
        <translation>&amp;Sfoglia…</translation>
    </message>
    <message>
        <source>&amp;Create or open study</source>
        <translation>&amp;Crea o apri lo studio</translation>
    </message>
</context>
<context>
    <name>swaylab::GuidedSession</name>
    <message>
        <source>%1 Ask the patient to step onto the plate.</source>
        <translation>%1 Chiedere al paziente di salire sulla pedana.</translation>
    </message>
    <message>
        <source>Idle</source>
        <translation>In attesa</translation>
    </message>
    <message>
        <source>Tare</source>
        <translation>Azzeramento</translation>
    </message>
    <message>
        <source>Weight check</source>
        <translation>Controllo del peso</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>Pronto</translation>
    </message>
    <message>
        <source>Countdown</source>
        <translation>Conto alla rovescia</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>Registrazione</translation>
    </message>
    <message>
        <source>Analysing</source>
        <translation>Analisi</translation>
    </message>
    <message>
        <source>Trial stopped</source>
        <translation>Prova interrotta</translation>
    </message>
    <message>
        <source>Finished</source>
        <translation>Terminato</translation>
    </message>
    <message>
        <source>Aborted</source>
        <translation>Annullato</translation>
    </message>
    <message>
        <source>The protocol has no trials.</source>
        <translation>Il protocollo non ha prove.</translation>
    </message>
    <message>
        <source>No device to record with.</source>
        <translation>Nessun dispositivo per registrare.</translation>
    </message>
    <message>
        <source>Make sure nobody is on the plate, then press Tare.</source>
        <translation>Verificare che la pedana sia libera, poi premere Azzera.</translation>
    </message>
    <message>
        <source>%1 (%2 of %3): ask the patient to stand on the plate.</source>
        <translation>%1 (%2 di %3): chiedere al paziente di salire sulla pedana.</translation>
    </message>
    <message>
        <source>Taring… keep the plate empty.</source>
        <translation>Azzeramento… lasciare la pedana libera.</translation>
    </message>
    <message>
        <source>Weight check skipped by the examiner. %1</source>
        <translation>Controllo del peso saltato dall'esaminatore. %1</translation>
    </message>
    <message>
        <source>Load %1 N (%2 kg). %3</source>
        <translation>Carico %1 N (%2 kg). %3</translation>
    </message>
    <message>
        <source>the patient stepped off the plate at %1 s</source>
        <translation>il paziente è sceso dalla pedana a %1 s</translation>
    </message>
    <message>
        <source>left</source>
        <translation>sinistro</translation>
    </message>
    <message>
        <source>right</source>
        <translation>destro</translation>
    </message>
    <message>
        <source>the %1 foot lifted at %2 s</source>
        <translation>il piede %1 si è sollevato a %2 s</translation>
    </message>
    <message>
        <source>the device stopped sending data</source>
        <translation>il dispositivo ha smesso di inviare dati</translation>
    </message>
    <message>
        <source>Recording interrupted: %1. The part recorded so far is kept.</source>
        <translation>Registrazione interrotta: %1. La parte registrata finora è conservata.</translation>
    </message>
    <message>
        <source>device: %1</source>
        <translation>dispositivo: %1</translation>
    </message>
    <message>
        <source>The device stopped before the trial: %1.</source>
        <translation>Il dispositivo si è fermato prima della prova: %1.</translation>
    </message>
    <message>
        <source>The device stopped before the trial started (%1). Check it, then redo.</source>
        <translation>Il dispositivo si è fermato prima dell'inizio della prova (%1). Controllarlo, poi ripetere.</translation>
    </message>
    <message>
        <source>Analysing %1…</source>
        <translation>Analisi di %1…</translation>
    </message>
    <message>
        <source>The trial could not be stored: %1</source>
        <translation>Impossibile salvare la prova: %1</translation>
    </message>
    <message>
        <source>Storing failed: %1. Free disk space or check the study folder, then redo.</source>
        <translation>Salvataggio non riuscito: %1. Liberare spazio su disco o controllare la cartella dello studio, poi ripetere.</translation>
    </message>
    <message>
        <source>Run aborted; %1 trial(s) stored.</source>
        <translation>Sessione annullata; %1 prova/e salvata/e.</translation>
    </message>
    <message>
        <source>%1 stopped: %2. Redo this trial, keep it and go on, or abort.</source>
        <translation>%1 interrotta: %2. Ripetere la prova, tenerla e proseguire, oppure annullare.</translation>
    </message>
    <message>
        <source>Protocol complete: %1 trial(s) stored.</source>
        <translation>Protocollo completato: %1 prova/e salvata/e.</translation>
    </message>
    <message>
        <source>Countdown cancelled. %1</source>
        <translation>Conto alla rovescia annullato. %1</translation>
    </message>
    <message>
        <source>stopped by the examiner</source>
        <translation>interrotta dall'esaminatore</translation>
    </message>
    <message>
        <source>aborted by the examiner</source>
        <translation>annullata dall'esaminatore</translation>
    </message>
    <message>
        <source>The acquisition journal cannot be written (%1). The trial goes on and is stored at its end, but a crash before then would lose it.</source>
        <translation>Il giornale di acquisizione non può essere scritto (%1). La prova continua e viene salvata alla fine, ma un arresto anomalo prima di allora la perderebbe.</translation>
    </message>
    <message>
        <source>The device cannot be started: %1</source>
        <translation>Il dispositivo non può essere avviato: %1</translation>
    </message>
    <message>
        <source>Trial stored</source>
        <translation>Prova salvata</translation>
    </message>
    <message>
        <source>%1 stored (%2 s). Redo it, or keep it to end the protocol (Space).</source>
        <translation>%1 salvata (%2 s). La ripeta, oppure la tenga per concludere il protocollo (Spazio).</translation>
    </message>
    <message>
        <source>%1 stored (%2 s). Redo it, or keep it and go on to the next trial (Space).</source>
        <translation>%1 salvata (%2 s). La ripeta, oppure la tenga e passi alla prova successiva (Spazio).</translation>
    </message>
    <message>
        <source>redone by the examiner</source>
        <translation>ripetuta dall'esaminatore</translation>
    </message>
    <message>
        <source>The trial to redo could not be marked rejected: %1</source>
        <translation>La prova da ripetere non ha potuto essere segnata come rifiutata: %1</translation>
    </message>
    <message>
        <source>Device settings ignored: %1</source>
        <translation>Impostazioni del dispositivo ignorate: %1</translation>
    </message>
    <message>
        <source>This device sends no force-plate data (an IMU alone): a guided protocol needs a plate. Record the IMU alone with swaylab-cli record, or import its file.</source>
        <translation>Questo dispositivo non invia dati di pedana (solo un'IMU): un protocollo guidato richiede una pedana. Registrare l'IMU da sola con swaylab-cli record, o importarne il file.</translation>
    </message>
</context>
<context>
    <name>swaylab::ImportDialog</name>
    <message>
        <source>Import recordings</source>
        <translation>Importa registrazioni</translation>
    </message>
    <message>
        <source>The condition of each recording (used for the norms, the quotients and the trends):</source>
        <translation>La condizione di ogni registrazione (usata per le norme, i quozienti e gli andamenti):</translation>
    </message>
    <message>
        <source>Conditions from a protocol…</source>
        <translation>Condizioni da un protocollo…</translation>
    </message>
    <message>
        <source>File</source>
        <translation>File</translation>
    </message>
    <message>
        <source>Condition</source>
        <translation>Condizione</translation>
    </message>
    <message>
        <source>Import</source>
        <translation>Importazione</translation>
    </message>
</context>
<context>
    <name>swaylab::LiveView</name>
    <message>
        <source>COP stabilogram</source>
        <translation>Stabilogramma del COP</translation>
    </message>
    <message>
        <source>COP (last 2 s)</source>
        <translation>COP (ultimi 2 s)</translation>
    </message>
    <message>
        <source>COP, older</source>
        <translation>COP, precedente</translation>
    </message>
    <message>
        <source>COM (live estimate)</source>
        <translation>COM (stima in tempo reale)</translation>
    </message>
    <message>
        <source>COP now</source>
        <translation>COP attuale</translation>
    </message>
    <message>
        <source>COP and COM time series</source>
        <translation>Serie temporali di COP e COM</translation>
    </message>
    <message>
        <source>AP [mm]</source>
        <translation>AP [mm]</translation>
    </message>
    <message>
        <source>ML [mm]</source>
        <translation>ML [mm]</translation>
    </message>
    <message>
        <source>time [s]</source>
        <translation>tempo [s]</translation>
    </message>
    <message>
        <source>Trunk sway angle</source>
        <translation>Angolo di oscillazione del tronco</translation>
    </message>
    <message>
        <source>AP</source>
        <translation>AP</translation>
    </message>
    <message>
        <source>ML</source>
        <translation>ML</translation>
    </message>
    <message>
        <source>No device running</source>
        <translation>Nessun dispositivo attivo</translation>
    </message>
    <message>
        <source>Load on the plate</source>
        <translation>Carico sulla pedana</translation>
    </message>
    <message>
        <source>Dropped samples</source>
        <translation>Campioni persi</translation>
    </message>
    <message>
        <source>Clipped samples</source>
        <translation>Campioni saturati</translation>
    </message>
    <message>
        <source>Load —</source>
        <translation>Carico —</translation>
    </message>
    <message>
        <source>Drops 0</source>
        <translation>Persi 0</translation>
    </message>
    <message>
        <source>Clipping 0</source>
        <translation>Saturazione 0</translation>
    </message>
    <message>
        <source>Load %1 N (%2 % BW)</source>
        <translation>Carico %1 N (%2 % del peso)</translation>
    </message>
    <message>
        <source>Load %1 N</source>
        <translation>Carico %1 N</translation>
    </message>
    <message>
        <source>Drops %1 · gaps %2</source>
        <translation>Persi %1 · lacune %2</translation>
    </message>
    <message>
        <source>Clipping %1</source>
        <translation>Saturazione %1</translation>
    </message>
    <message>
        <source>COP (AP)</source>
        <translation>COP (AP)</translation>
    </message>
    <message>
        <source>COP (ML)</source>
        <translation>COP (ML)</translation>
    </message>
    <message>
        <source>ML [%1] (right +)</source>
        <translation>ML [%1] (destra +)</translation>
    </message>
    <message>
        <source>AP [%1] (anterior +)</source>
        <translation>AP [%1] (anteriore +)</translation>
    </message>
    <message>
        <source>AP [%1]</source>
        <translation>AP [%1]</translation>
    </message>
    <message>
        <source>ML [%1]</source>
        <translation>ML [%1]</translation>
    </message>
    <message>
        <source>time %1 s</source>
        <translation>tempo %1 s</translation>
    </message>
    <message>
        <source>trunk [°]</source>
        <translation>tronco [°]</translation>
    </message>
</context>
<context>
    <name>swaylab::LosView</name>
    <message>
        <source>Limits of stability targets</source>
        <translation>Bersagli dei limiti di stabilità</translation>
    </message>
    <message>
        <source>ML sway angle [°] (right +)</source>
        <translation>angolo di oscillazione ML [°] (destra +)</translation>
    </message>
    <message>
        <source>AP sway angle [°] (anterior +)</source>
        <translation>angolo di oscillazione AP [°] (anteriore +)</translation>
    </message>
    <message>
        <source>theoretical limits (Nashner 1993)</source>
        <translation>limiti teorici (Nashner 1993)</translation>
    </message>
    <message>
        <source>COM path</source>
        <translation>traiettoria del COM</translation>
    </message>
    <message>
        <source>COM</source>
        <translation>COM</translation>
    </message>
    <message>
        <source>Targets appear one at a time. Lean towards the lit target, hold, and come back.</source>
        <translation>I bersagli compaiono uno alla volta. Inclinarsi verso il bersaglio acceso, mantenere e tornare al centro.</translation>
    </message>
    <message>
        <source>Limits of stability results per direction</source>
        <translation>Risultati dei limiti di stabilità per direzione</translation>
    </message>
    <message>
        <source>Direction</source>
        <translation>Direzione</translation>
    </message>
    <message>
        <source>Reaction time [s]</source>
        <translation>Tempo di reazione [s]</translation>
    </message>
    <message>
        <source>Movement velocity [°/s]</source>
        <translation>Velocità del movimento [°/s]</translation>
    </message>
    <message>
        <source>Endpoint excursion [% of limit]</source>
        <translation>Escursione al punto finale [% del limite]</translation>
    </message>
    <message>
        <source>Maximum excursion [% of limit]</source>
        <translation>Escursione massima [% del limite]</translation>
    </message>
    <message>
        <source>Directional control [%]</source>
        <translation>Controllo direzionale [%]</translation>
    </message>
    <message>
        <source>RT [s]</source>
        <translation>TR [s]</translation>
    </message>
    <message>
        <source>MVL [°/s]</source>
        <translation>VM [°/s]</translation>
    </message>
    <message>
        <source>EPE [%]</source>
        <translation>EPF [%]</translation>
    </message>
    <message>
        <source>MXE [%]</source>
        <translation>EM [%]</translation>
    </message>
    <message>
        <source>DCL [%]</source>
        <translation>CD [%]</translation>
    </message>
    <message>
        <source>Lean towards the green target: %1.</source>
        <translation>Inclinarsi verso il bersaglio verde: %1.</translation>
    </message>
    <message>
        <source>Come back to the centre and stand still.</source>
        <translation>Tornare al centro e restare fermi.</translation>
    </message>
    <message>
        <source>Composite (mean)</source>
        <translation>Composito (media)</translation>
    </message>
</context>
<context>
    <name>swaylab::MainWindow</name>
    <message>
        <source>SwayLab %1</source>
        <translation>SwayLab %1</translation>
    </message>
    <message>
        <source>Protocols</source>
        <translation>Protocolli</translation>
    </message>
    <message>
        <source>&amp;Patient</source>
        <translation>&amp;Paziente</translation>
    </message>
    <message>
        <source>&amp;Acquisition</source>
        <translation>&amp;Acquisizione</translation>
    </message>
    <message>
        <source>&amp;Review</source>
        <translation>&amp;Revisione</translation>
    </message>
    <message>
        <source>T&amp;rends</source>
        <translation>&amp;Andamento</translation>
    </message>
    <message>
        <source>Patients</source>
        <translation>Pazienti</translation>
    </message>
    <message>
        <source>Acquisition</source>
        <translation>Acquisizione</translation>
    </message>
    <message>
        <source> Device: </source>
        <translation> Dispositivo: </translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Avvia</translation>
    </message>
    <message>
        <source>Start or stop recording (Space)</source>
        <translation>Avvia o ferma la registrazione (Spazio)</translation>
    </message>
    <message>
        <source>Device: none</source>
        <translation>Dispositivo: nessuno</translation>
    </message>
    <message>
        <source>Device: %1 %2</source>
        <translation>Dispositivo: %1 %2</translation>
    </message>
    <message>
        <source>Device error: %1</source>
        <translation>Errore del dispositivo: %1</translation>
    </message>
    <message>
        <source>Study</source>
        <translation>Studio</translation>
    </message>
    <message>
        <source>Cannot open the study %1: %2</source>
        <translation>Impossibile aprire lo studio %1: %2</translation>
    </message>
    <message>
        <source>SwayLab %1 — %2</source>
        <translation>SwayLab %1 — %2</translation>
    </message>
    <message>
        <source>Recovered trials</source>
        <translation>Prove recuperate</translation>
    </message>
    <message numerus="yes">
        <source>%n recording(s) interrupted last time were recovered from the journal and stored with the status "recovered".</source>
        <translation>
            <numerusform>%n registrazione/i interrotta/e l'ultima volta è/sono stata/e recuperata/e dal giornale e salvata/e con lo stato "recovered".</numerusform><numerusform>%n registrazione/i interrotta/e l'ultima volta è/sono stata/e recuperata/e dal giornale e salvata/e con lo stato "recovered".</numerusform></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;File</translation>
    </message>
    <message>
        <source>&amp;New study…</source>
        <translation>&amp;Nuovo studio…</translation>
    </message>
    <message>
        <source>Folder for the new study</source>
        <translation>Cartella per il nuovo studio</translation>
    </message>
    <message>
        <source>&amp;Open study…</source>
        <translation>&amp;Apri studio…</translation>
    </message>
    <message>
        <source>Open a study folder</source>
        <translation>Apri la cartella di uno studio</translation>
    </message>
    <message>
        <source>&amp;Import recordings…</source>
        <translation>&amp;Importa registrazioni…</translation>
    </message>
    <message>
        <source>Ctrl+I</source>
        <translation>Ctrl+I</translation>
    </message>
    <message>
        <source>Select a patient first.</source>
        <translation>Selezionare prima un paziente.</translation>
    </message>
    <message>
        <source>Import recordings</source>
        <translation>Importa registrazioni</translation>
    </message>
    <message>
        <source>&amp;Settings…</source>
        <translation>&amp;Impostazioni…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Esci</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Modifica</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Annulla</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Ripeti</translation>
    </message>
    <message>
        <source>&amp;New patient…</source>
        <translation>&amp;Nuovo paziente…</translation>
    </message>
    <message>
        <source>&amp;Edit patient…</source>
        <translation>&amp;Modifica paziente…</translation>
    </message>
    <message>
        <source>&amp;Delete patient…</source>
        <translation>&amp;Elimina paziente…</translation>
    </message>
    <message>
        <source>&amp;Find patient</source>
        <translation>&amp;Cerca paziente</translation>
    </message>
    <message>
        <source>&amp;Tare</source>
        <translation>&amp;Azzera</translation>
    </message>
    <message>
        <source>Ctrl+T</source>
        <translation>Ctrl+T</translation>
    </message>
    <message>
        <source>Re&amp;port</source>
        <translation>Re&amp;ferto</translation>
    </message>
    <message>
        <source>Print &amp;preview…</source>
        <translation>&amp;Anteprima di stampa…</translation>
    </message>
    <message>
        <source>&amp;Export PDF…</source>
        <translation>&amp;Esporta PDF…</translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <source>Export the report</source>
        <translation>Esporta il referto</translation>
    </message>
    <message>
        <source>report.pdf</source>
        <translation>referto.pdf</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>&amp;Anonymised</source>
        <translation>A&amp;nonimo</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Aiuto</translation>
    </message>
    <message>
        <source>&amp;About SwayLab</source>
        <translation>&amp;Informazioni su SwayLab</translation>
    </message>
    <message>
        <source>About SwayLab</source>
        <translation>Informazioni su SwayLab</translation>
    </message>
    <message>
        <source>&lt;b&gt;SwayLab %1&lt;/b&gt;&lt;br&gt;Open-source posturography workstation.&lt;br&gt;GPL-3.0-or-later.</source>
        <translation>&lt;b&gt;SwayLab %1&lt;/b&gt;&lt;br&gt;Postazione di posturografia open source.&lt;br&gt;GPL-3.0-or-later.</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Ferma</translation>
    </message>
    <message>
        <source>Replay</source>
        <translation>Riproduzione</translation>
    </message>
    <message>
        <source>Protocol</source>
        <translation>Protocollo</translation>
    </message>
    <message>
        <source>Select a patient first (or create one with Ctrl+N).</source>
        <translation>Selezionare prima un paziente (o crearne uno con Ctrl+N).</translation>
    </message>
    <message>
        <source>Analysis settings ignored: %1</source>
        <translation>Impostazioni di analisi ignorate: %1</translation>
    </message>
    <message>
        <source>%1 · MRN %2 · %3 cm · %4 kg</source>
        <translation>%1 · MRN %2 · %3 cm · %4 kg</translation>
    </message>
    <message>
        <source>Imported %1 of %2 recording(s) into %3.</source>
        <translation>Importate %1 di %2 registrazioni per %3.</translation>
    </message>
    <message>
        <source>Import</source>
        <translation>Importazione</translation>
    </message>
    <message>
        <source>Some files were not imported:
%1</source>
        <translation>Alcuni file non sono stati importati:
%1</translation>
    </message>
    <message>
        <source>Report written: %1 (%2 page(s)).</source>
        <translation>Referto scritto: %1 (%2 pagina/e).</translation>
    </message>
    <message>
        <source>Report</source>
        <translation>Referto</translation>
    </message>
    <message>
        <source>Settings saved.</source>
        <translation>Impostazioni salvate.</translation>
    </message>
    <message>
        <source>idle</source>
        <translation>inattivo</translation>
    </message>
    <message>
        <source>ready</source>
        <translation>pronto</translation>
    </message>
    <message>
        <source>running</source>
        <translation>in funzione</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>fermo</translation>
    </message>
    <message>
        <source>finished</source>
        <translation>terminato</translation>
    </message>
    <message>
        <source>error</source>
        <translation>errore</translation>
    </message>
    <message>
        <source>released</source>
        <translation>rilasciato</translation>
    </message>
    <message>
        <source>&amp;Re-analyse study…</source>
        <translation>&amp;Rianalizza lo studio…</translation>
    </message>
    <message>
        <source>Analyse every trial of the study again with the current analysis settings</source>
        <translation>Analizza di nuovo tutte le prove dello studio con le impostazioni di analisi attuali</translation>
    </message>
    <message>
        <source>Open a study first.</source>
        <translation>Aprire prima uno studio.</translation>
    </message>
    <message>
        <source>Finish or abort the running protocol first.</source>
        <translation>Terminare o interrompere prima il protocollo in corso.</translation>
    </message>
    <message>
        <source>Re-analysis cancelled: %1 trial(s) re-analysed.</source>
        <translation>Rianalisi annullata: %1 prova/e rianalizzata/e.</translation>
    </message>
    <message>
        <source>Re-analysed %1 trial(s) in %2 s (preset %3).</source>
        <translation>Rianalizzata/e %1 prova/e in %2 s (preset %3).</translation>
    </message>
    <message>
        <source>Re-analysis</source>
        <translation>Rianalisi</translation>
    </message>
    <message numerus="yes">
        <source>%n trial(s) could not be re-analysed:</source>
        <translation>
            <numerusform>Non è stato possibile rianalizzare %n prova/e:</numerusform><numerusform>Non è stato possibile rianalizzare %n prova/e:</numerusform></translation>
    </message>
    <message>
        <source>Examiner</source>
        <translation>Esaminatore</translation>
    </message>
    <message>
        <source>Your name as the examiner printed on reports (Settings changes it):</source>
        <translation>Il suo nome come esaminatore sui referti (si cambia nelle Impostazioni):</translation>
    </message>
    <message>
        <source>End it and start</source>
        <translation>Concludilo e avvia</translation>
    </message>
    <message>
        <source>&amp;Abort run…</source>
        <translation>&amp;Interrompi la sessione…</translation>
    </message>
    <message>
        <source>Tare</source>
        <translation>Azzeramento</translation>
    </message>
    <message>
        <source>Start trial</source>
        <translation>Avvia prova</translation>
    </message>
    <message>
        <source>Stop trial</source>
        <translation>Ferma prova</translation>
    </message>
    <message>
        <source>Redo trial</source>
        <translation>Ripeti prova</translation>
    </message>
    <message>
        <source>Keep and continue</source>
        <translation>Tieni e continua</translation>
    </message>
    <message>
        <source>End the protocol?</source>
        <translation>Concludere il protocollo?</translation>
    </message>
    <message>
        <source>%1 is being recorded. End the protocol now? The part recorded so far is kept, stored as aborted.</source>
        <translation>%1 in registrazione. Concludere ora il protocollo? La parte registrata finora viene tenuta, salvata come interrotta.</translation>
    </message>
    <message>
        <source>End the protocol %1 now? The trials stored so far are kept.</source>
        <translation>Concludere ora il protocollo %1? Le prove salvate finora vengono tenute.</translation>
    </message>
    <message>
        <source>Continue recording</source>
        <translation>Continua a registrare</translation>
    </message>
    <message>
        <source>Continue</source>
        <translation>Continua</translation>
    </message>
    <message>
        <source>End protocol</source>
        <translation>Concludi il protocollo</translation>
    </message>
    <message>
        <source>Cannot start %1: %2</source>
        <translation>Impossibile avviare %1: %2</translation>
    </message>
    <message numerus="yes">
        <source>Protocol ended early: %n trial(s) stored.</source>
        <translation>
            <numerusform>Protocollo concluso in anticipo: %n prova/e salvata/e.</numerusform><numerusform>Protocollo concluso in anticipo: %n prova/e salvata/e.</numerusform></translation>
    </message>
    <message numerus="yes">
        <source>All protocols done: %n trial(s) stored.</source>
        <translation>
            <numerusform>Tutti i protocolli completati: %n prova/e salvata/e.</numerusform><numerusform>Tutti i protocolli completati: %n prova/e salvata/e.</numerusform></translation>
    </message>
    <message>
        <source>End and close</source>
        <translation>Concludi e chiudi</translation>
    </message>
    <message>
        <source>&amp;User guide</source>
        <translation>&amp;Guida per l'utente</translation>
    </message>
    <message>
        <source>SwayLab user guide</source>
        <translation>Guida per l'utente di SwayLab</translation>
    </message>
    <message>
        <source>Interrupted recordings</source>
        <translation>Registrazioni interrotte</translation>
    </message>
    <message>
        <source>Some recordings interrupted last time could not be recovered now:
%1</source>
        <translation>Alcune registrazioni interrotte l'ultima volta non hanno potuto essere recuperate ora:
%1</translation>
    </message>
    <message>
        <source>Recordings (*.c3d *.C3D *.csv *.tsv *.txt *.h5 *.zip);;All files (*)</source>
        <translation>Registrazioni (*.c3d *.C3D *.csv *.tsv *.txt *.h5 *.zip);;Tutti i file (*)</translation>
    </message>
    <message>
        <source>Import a phone &amp;export folder…</source>
        <translation>Importa la cartella di un &amp;export del telefono…</translation>
    </message>
    <message>
        <source>Phone export folder (phyphox, Sensor Logger)</source>
        <translation>Cartella di un export del telefono (phyphox, Sensor Logger)</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Impostazioni</translation>
    </message>
    <message>
        <source>The study's device settings were not saved: %1</source>
        <translation>Le impostazioni dei dispositivi dello studio non sono state salvate: %1</translation>
    </message>
    <message>
        <source>Sign in to the registry</source>
        <translation>Accesso al registro</translation>
    </message>
    <message>
        <source>The study %1 keeps its registry on %2.
%3</source>
        <translation>Lo studio %1 tiene il registro su %2.
%3</translation>
    </message>
    <message>
        <source>a server</source>
        <translation>un server</translation>
    </message>
    <message>
        <source>&amp;Role:</source>
        <translation>&amp;Ruolo:</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>&amp;Password:</translation>
    </message>
    <message>
        <source>Registry: %1:%2/%3</source>
        <translation>Registro: %1:%2/%3</translation>
    </message>
    <message>
        <source> · %1 (%2)</source>
        <translation> · %1 (%2)</translation>
    </message>
    <message>
        <source>admin</source>
        <translation>amministratore</translation>
    </message>
    <message>
        <source>examiner</source>
        <translation>esaminatore</translation>
    </message>
    <message numerus="yes">
        <source> · %n trial(s) kept locally, registered when the server is back</source>
        <translation>
            <numerusform> · %n prova/e conservata/e in locale, registrata/e quando il server torna disponibile</numerusform><numerusform> · %n prova/e conservata/e in locale, registrata/e quando il server torna disponibile</numerusform></translation>
    </message>
    <message>
        <source>The registry server cannot be reached: %1</source>
        <translation>Il server del registro non è raggiungibile: %1</translation>
    </message>
    <message numerus="yes">
        <source>%n trial(s) recorded while the server was down are now registered.</source>
        <translation>
            <numerusform>%n prova/e registrata/e mentre il server era fuori servizio ora è/sono nel registro.</numerusform><numerusform>%n prova/e registrata/e mentre il server era fuori servizio ora è/sono nel registro.</numerusform></translation>
    </message>
    <message>
        <source>The registry cannot be read now: %1</source>
        <translation>Il registro non può essere letto ora: %1</translation>
    </message>
    <message>
        <source>Not done: %1</source>
        <translation>Non eseguito: %1</translation>
    </message>
    <message>
        <source>SwayLab</source>
        <translation>SwayLab</translation>
    </message>
</context>
<context>
    <name>swaylab::PatientDialog</name>
    <message>
        <source>Edit patient</source>
        <translation>Modifica paziente</translation>
    </message>
    <message>
        <source>New patient</source>
        <translation>Nuovo paziente</translation>
    </message>
    <message>
        <source>Medical record number</source>
        <translation>Numero di cartella clinica</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nome</translation>
    </message>
    <message>
        <source>Birth date</source>
        <translation>Data di nascita</translation>
    </message>
    <message>
        <source>Height in cm</source>
        <translation>Altezza in cm</translation>
    </message>
    <message>
        <source>Mass in kg</source>
        <translation>Massa in kg</translation>
    </message>
    <message>
        <source>Sex</source>
        <translation>Sesso</translation>
    </message>
    <message>
        <source>Female</source>
        <translation>Femmina</translation>
    </message>
    <message>
        <source>Male</source>
        <translation>Maschio</translation>
    </message>
    <message>
        <source>Other / not stated</source>
        <translation>Altro / non dichiarato</translation>
    </message>
    <message>
        <source>Dominant side</source>
        <translation>Lato dominante</translation>
    </message>
    <message>
        <source>Not recorded</source>
        <translation>Non registrato</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>Destra</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>Sinistra</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Note</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Nome:</translation>
    </message>
    <message>
        <source>&amp;MRN:</source>
        <translation>&amp;MRN:</translation>
    </message>
    <message>
        <source>&amp;Birth date:</source>
        <translation>&amp;Data di nascita:</translation>
    </message>
    <message>
        <source>&amp;Sex:</source>
        <translation>&amp;Sesso:</translation>
    </message>
    <message>
        <source>&amp;Height [cm]:</source>
        <translation>&amp;Altezza [cm]:</translation>
    </message>
    <message>
        <source>M&amp;ass [kg]:</source>
        <translation>M&amp;assa [kg]:</translation>
    </message>
    <message>
        <source>&amp;Dominant side:</source>
        <translation>Lato do&amp;minante:</translation>
    </message>
    <message>
        <source>N&amp;otes:</source>
        <translation>N&amp;ote:</translation>
    </message>
    <message>
        <source>("%1" is not a number)</source>
        <translation>("%1" non è un numero)</translation>
    </message>
    <message>
        <source>Discard changes?</source>
        <translation>Scartare le modifiche?</translation>
    </message>
    <message>
        <source>You have changed this patient's record. Discard the changes?</source>
        <translation>La scheda del paziente è stata modificata. Scartare le modifiche?</translation>
    </message>
    <message>
        <source>e.g. %1 or 1961-04-23</source>
        <translation>es. %1 o 1961-04-23</translation>
    </message>
    <message>
        <source>Calendar…</source>
        <translation>Calendario…</translation>
    </message>
    <message>
        <source>Choose the birth date on a calendar</source>
        <translation>Scegliere la data di nascita su un calendario</translation>
    </message>
</context>
<context>
    <name>swaylab::PatientPage</name>
    <message>
        <source>Visits and trials</source>
        <translation>Visite e prove</translation>
    </message>
    <message>
        <source>Visit / trial</source>
        <translation>Visita / prova</translation>
    </message>
    <message>
        <source>Protocol</source>
        <translation>Protocollo</translation>
    </message>
    <message>
        <source>Condition</source>
        <translation>Condizione</translation>
    </message>
    <message>
        <source>Rep.</source>
        <translation>Rip.</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Stato</translation>
    </message>
    <message>
        <source>Duration [s]</source>
        <translation>Durata [s]</translation>
    </message>
    <message>
        <source>&lt;i&gt;Select a patient in the list.&lt;/i&gt;</source>
        <translation>&lt;i&gt;Selezionare un paziente nell'elenco.&lt;/i&gt;</translation>
    </message>
    <message>
        <source>female</source>
        <translation>femmina</translation>
    </message>
    <message>
        <source>male</source>
        <translation>maschio</translation>
    </message>
    <message>
        <source>sex not stated</source>
        <translation>sesso non dichiarato</translation>
    </message>
    <message>
        <source>&lt;h2&gt;%1&lt;/h2&gt;&lt;p&gt;MRN &lt;b&gt;%2&lt;/b&gt; · born %3 (%4 years) · %5 · %6 cm · %7 kg · BMI %8%9&lt;/p&gt;</source>
        <translation>&lt;h2&gt;%1&lt;/h2&gt;&lt;p&gt;MRN &lt;b&gt;%2&lt;/b&gt; · nato/a il %3 (%4 anni) · %5 · %6 cm · %7 kg · IMC %8%9&lt;/p&gt;</translation>
    </message>
    <message>
        <source>?</source>
        <translation>?</translation>
    </message>
    <message>
        <source>Visit %1</source>
        <translation>Visita %1</translation>
    </message>
    <message numerus="yes">
        <source>%n trial(s)</source>
        <translation>
            <numerusform>%n prova/e</numerusform><numerusform>%n prova/e</numerusform></translation>
    </message>
    <message>
        <source>&lt;b&gt;Session summary, %1&lt;/b&gt;&lt;br&gt;%2</source>
        <translation>&lt;b&gt;Riepilogo della seduta, %1&lt;/b&gt;&lt;br&gt;%2</translation>
    </message>
    <message>
        <source>Set condition…</source>
        <translation>Imposta la condizione…</translation>
    </message>
    <message>
        <source>Delete trial…</source>
        <translation>Elimina la prova…</translation>
    </message>
    <message>
        <source>%1 · %2</source>
        <translation>%1 · %2</translation>
    </message>
    <message>
        <source>No condition: not compared with norms, quotients or trends. F2 sets it.</source>
        <translation>Nessuna condizione: non confrontata con norme, quozienti o andamenti. F2 la imposta.</translation>
    </message>
    <message>
        <source>Open in review</source>
        <translation>Apri in revisione</translation>
    </message>
    <message>
        <source>Export as CSV…</source>
        <translation>Esporta in CSV…</translation>
    </message>
    <message>
        <source>Export trial</source>
        <translation>Esporta la prova</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Restore a deleted trial…</source>
        <translation>Ripristina una prova eliminata…</translation>
    </message>
    <message>
        <source>Condition of this trial:</source>
        <translation>Condizione di questa prova:</translation>
    </message>
    <message>
        <source>Delete trial</source>
        <translation>Elimina la prova</translation>
    </message>
    <message>
        <source>Delete the trial of %1 (%2, repetition %3)? It can be restored later.</source>
        <translation>Eliminare la prova del %1 (%2, ripetizione %3)? Potrà essere ripristinata.</translation>
    </message>
    <message>
        <source>%1 · %2 · repetition %3</source>
        <translation>%1 · %2 · ripetizione %3</translation>
    </message>
    <message>
        <source>Restore trial</source>
        <translation>Ripristina la prova</translation>
    </message>
    <message>
        <source>Deleted trial:</source>
        <translation>Prova eliminata:</translation>
    </message>
    <message>
        <source>Area 95 % [%1]</source>
        <translation>Area 95 % [%1]</translation>
    </message>
    <message>
        <source>Velocity [%1]</source>
        <translation>Velocità [%1]</translation>
    </message>
    <message>
        <source>%1 · rejected</source>
        <translation>%1 · rifiutata</translation>
    </message>
    <message>
        <source>Rejected: %1</source>
        <translation>Rifiutata: %1</translation>
    </message>
    <message>
        <source>&lt;i&gt;The registry cannot be read now: %1&lt;/i&gt;</source>
        <translation>&lt;i&gt;Il registro non può essere letto ora: %1&lt;/i&gt;</translation>
    </message>
</context>
<context>
    <name>swaylab::PatientsPanel</name>
    <message>
        <source>Name</source>
        <translation>Nome</translation>
    </message>
    <message>
        <source>MRN</source>
        <translation>MRN</translation>
    </message>
    <message>
        <source>Born</source>
        <translation>Nato/a</translation>
    </message>
    <message>
        <source>Sex</source>
        <translation>Sesso</translation>
    </message>
    <message>
        <source>Last visit</source>
        <translation>Ultima visita</translation>
    </message>
    <message>
        <source>Search patients by name or MRN</source>
        <translation>Cerca pazienti per nome o MRN</translation>
    </message>
    <message>
        <source>Search name or MRN…  (Ctrl+F)</source>
        <translation>Cerca nome o MRN…  (Ctrl+F)</translation>
    </message>
    <message>
        <source>Patients</source>
        <translation>Pazienti</translation>
    </message>
    <message>
        <source>Drop recordings (C3D, CSV/TSV, HDF5) on a patient to import them</source>
        <translation>Trascinare le registrazioni (C3D, CSV/TSV, HDF5) su un paziente per importarle</translation>
    </message>
    <message>
        <source>&amp;New…</source>
        <translation>&amp;Nuovo…</translation>
    </message>
    <message>
        <source>New patient (Ctrl+N)</source>
        <translation>Nuovo paziente (Ctrl+N)</translation>
    </message>
    <message>
        <source>&amp;Edit…</source>
        <translation>&amp;Modifica…</translation>
    </message>
    <message>
        <source>&amp;Delete</source>
        <translation>&amp;Elimina</translation>
    </message>
    <message>
        <source>Move the patient to the deleted list (Del); undo with Ctrl+Z</source>
        <translation>Sposta il paziente tra gli eliminati (Canc); annulla con Ctrl+Z</translation>
    </message>
    <message>
        <source>No study is open. Use File ▸ New study or File ▸ Open study.</source>
        <translation>Nessuno studio aperto. Usare File ▸ Nuovo studio o File ▸ Apri studio.</translation>
    </message>
    <message>
        <source>No patients yet: press New… to add the first.</source>
        <translation>Ancora nessun paziente: premere Nuovo… per aggiungere il primo.</translation>
    </message>
    <message>
        <source>Patient %1 added.</source>
        <translation>Paziente %1 aggiunto.</translation>
    </message>
    <message>
        <source>Patient %1 saved (Ctrl+Z undoes).</source>
        <translation>Paziente %1 salvato (Ctrl+Z annulla).</translation>
    </message>
    <message>
        <source>Patient %1 moved to the deleted list (Ctrl+Z restores).</source>
        <translation>Paziente %1 spostato tra gli eliminati (Ctrl+Z ripristina).</translation>
    </message>
    <message>
        <source>New patient</source>
        <translation>Nuovo paziente</translation>
    </message>
    <message>
        <source>Edit patient</source>
        <translation>Modifica paziente</translation>
    </message>
    <message>
        <source>Delete patient</source>
        <translation>Elimina paziente</translation>
    </message>
    <message>
        <source>Delete %1 (MRN %2)? The patient and the trials are hidden from the lists; the files stay in the study, and Edit ▸ Undo brings them back.</source>
        <translation>Eliminare %1 (MRN %2)? Il paziente e le prove non compaiono più negli elenchi; i file restano nello studio e Modifica ▸ Annulla li ripristina.</translation>
    </message>
    <message>
        <source>The registry cannot be read now: %1</source>
        <translation>Il registro non può essere letto ora: %1</translation>
    </message>
</context>
<context>
    <name>swaylab::ProtocolPanel</name>
    <message>
        <source>Protocol</source>
        <translation>Protocollo</translation>
    </message>
    <message>
        <source>Start &amp;protocol</source>
        <translation>Avvia il &amp;protocollo</translation>
    </message>
    <message>
        <source>Run the chosen protocol for the selected patient</source>
        <translation>Esegue il protocollo scelto per il paziente selezionato</translation>
    </message>
    <message>
        <source>No protocol running</source>
        <translation>Nessun protocollo in corso</translation>
    </message>
    <message>
        <source>Instructions for the patient</source>
        <translation>Istruzioni per il paziente</translation>
    </message>
    <message>
        <source>Trial progress</source>
        <translation>Avanzamento della prova</translation>
    </message>
    <message>
        <source>&amp;Tare</source>
        <translation>&amp;Azzera</translation>
    </message>
    <message>
        <source>Zero the plate: nobody on it</source>
        <translation>Azzera la pedana: nessuno sopra</translation>
    </message>
    <message>
        <source>S&amp;kip weight check</source>
        <translation>Salta il controllo del &amp;peso</translation>
    </message>
    <message>
        <source>Go on although the load differs from the recorded mass</source>
        <translation>Prosegue anche se il carico differisce dalla massa registrata</translation>
    </message>
    <message>
        <source>Start trial (Space)</source>
        <translation>Avvia la prova (Spazio)</translation>
    </message>
    <message>
        <source>Instructions and countdown, then recording</source>
        <translation>Istruzioni e conto alla rovescia, poi registrazione</translation>
    </message>
    <message>
        <source>&amp;Redo trial</source>
        <translation>&amp;Ripeti la prova</translation>
    </message>
    <message>
        <source>Keep and &amp;continue</source>
        <translation>Tieni e &amp;continua</translation>
    </message>
    <message>
        <source>&amp;Abort</source>
        <translation>A&amp;nnulla</translation>
    </message>
    <message>
        <source>End the run; what was recorded is kept</source>
        <translation>Termina la sessione; quanto registrato è conservato</translation>
    </message>
    <message>
        <source>Trials of this run</source>
        <translation>Prove di questa sessione</translation>
    </message>
    <message>
        <source>%1
%2 condition(s) × %3, %4 s each.</source>
        <translation>%1
%2 condizione/i × %3, %4 s ciascuna.</translation>
    </message>
    <message>
        <source>Elapsed %1 s · remaining %2 s</source>
        <translation>Trascorsi %1 s · restanti %2 s</translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <source>%1 — %2 (trial %3 of %4)</source>
        <translation>%1 — %2 (prova %3 di %4)</translation>
    </message>
    <message>
        <source>Record this condition again (a stored trial is kept, marked as redone)</source>
        <translation>Registra di nuovo questa condizione (una prova salvata viene tenuta, segnata come ripetuta)</translation>
    </message>
    <message>
        <source>Keep the trial and go to the next one (Space)</source>
        <translation>Tiene la prova e passa alla successiva (Spazio)</translation>
    </message>
    <message>
        <source>%1
In this order: %2.</source>
        <translation>%1
In questo ordine: %2.</translation>
    </message>
    <message>
        <source>, then </source>
        <translation>, poi </translation>
    </message>
    <message>
        <source>Battery: %1</source>
        <translation>Batteria: %1</translation>
    </message>
    <message>
        <source>Protocol %1 of %2</source>
        <translation>Protocollo %1 di %2</translation>
    </message>
    <message>
        <source>%1: protocol %2 of %3</source>
        <translation>%1: protocollo %2 di %3</translation>
    </message>
    <message>
        <source>%1 (redone)</source>
        <translation>%1 (ripetuta)</translation>
    </message>
</context>
<context>
    <name>swaylab::ReviewView</name>
    <message>
        <source>&lt;i&gt;Open a trial from the patient page (double-click).&lt;/i&gt;</source>
        <translation>&lt;i&gt;Aprire una prova dalla pagina del paziente (doppio clic).&lt;/i&gt;</translation>
    </message>
    <message>
        <source>Ellipse convention</source>
        <translation>Convenzione dell'ellisse</translation>
    </message>
    <message>
        <source>95 % prediction ellipse (BDS norms)</source>
        <translation>ellisse di predizione al 95 % (norme BDS)</translation>
    </message>
    <message>
        <source>95 % confidence ellipse (Prieto 1996)</source>
        <translation>ellisse di confidenza al 95 % (Prieto 1996)</translation>
    </message>
    <message>
        <source>χ² ellipse (5.991)</source>
        <translation>ellisse χ² (5,991)</translation>
    </message>
    <message>
        <source>COM method</source>
        <translation>Metodo del COM</translation>
    </message>
    <message>
        <source>Normative data</source>
        <translation>Dati normativi</translation>
    </message>
    <message>
        <source>Stabilogram with the 95 % ellipse</source>
        <translation>Stabilogramma con l'ellisse al 95 %</translation>
    </message>
    <message>
        <source>COP and COM time series</source>
        <translation>Serie temporali di COP e COM</translation>
    </message>
    <message>
        <source>Power spectrum</source>
        <translation>Spettro di potenza</translation>
    </message>
    <message>
        <source>Stabilogram-diffusion plot</source>
        <translation>Grafico di diffusione dello stabilogramma</translation>
    </message>
    <message>
        <source>Trunk sway angle</source>
        <translation>Angolo di oscillazione del tronco</translation>
    </message>
    <message>
        <source>Export as %1…</source>
        <translation>Esporta come %1…</translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation>Esporta il grafico</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Esportazione</translation>
    </message>
    <message>
        <source>Cannot write %1.</source>
        <translation>Impossibile scrivere %1.</translation>
    </message>
    <message>
        <source>Stabilogram and time series</source>
        <translation>Stabilogramma e serie temporali</translation>
    </message>
    <message>
        <source>Spectrum and diffusion</source>
        <translation>Spettro e diffusione</translation>
    </message>
    <message>
        <source>Trunk (IMU)</source>
        <translation>Tronco (IMU)</translation>
    </message>
    <message>
        <source>Measures</source>
        <translation>Misure</translation>
    </message>
    <message>
        <source>Id</source>
        <translation>Id</translation>
    </message>
    <message>
        <source>Measure</source>
        <translation>Misura</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Valore</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Unità</translation>
    </message>
    <message>
        <source>Norm</source>
        <translation>Norma</translation>
    </message>
    <message>
        <source>z</source>
        <translation>z</translation>
    </message>
    <message>
        <source>Band</source>
        <translation>Fascia</translation>
    </message>
    <message>
        <source>Copy as tab-separated text</source>
        <translation>Copia come testo separato da tabulazioni</translation>
    </message>
    <message>
        <source>Notes on the trial</source>
        <translation>Note sulla prova</translation>
    </message>
    <message>
        <source>Reason for rejecting</source>
        <translation>Motivo dello scarto</translation>
    </message>
    <message>
        <source>Reason (required to reject), e.g. patient talked, arm movement</source>
        <translation>Motivo (obbligatorio per scartare), ad es. il paziente ha parlato, movimento del braccio</translation>
    </message>
    <message>
        <source>Acc&amp;ept trial</source>
        <translation>Acc&amp;etta la prova</translation>
    </message>
    <message>
        <source>Re&amp;ject trial</source>
        <translation>&amp;Scarta la prova</translation>
    </message>
    <message>
        <source>Reject trial</source>
        <translation>Scarta la prova</translation>
    </message>
    <message>
        <source>Give the reason for rejecting the trial.</source>
        <translation>Indicare il motivo dello scarto della prova.</translation>
    </message>
    <message>
        <source>&amp;Copy table</source>
        <translation>&amp;Copia la tabella</translation>
    </message>
    <message>
        <source>Ellipse:</source>
        <translation>Ellisse:</translation>
    </message>
    <message>
        <source>COM:</source>
        <translation>COM:</translation>
    </message>
    <message>
        <source>Norms:</source>
        <translation>Norme:</translation>
    </message>
    <message>
        <source>Notes:</source>
        <translation>Note:</translation>
    </message>
    <message>
        <source>&lt;b&gt;Cannot open the trial:&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;Impossibile aprire la prova:&lt;/b&gt; %1</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; · %2 · %3, repetition %4 · %5 · status &lt;b&gt;%6&lt;/b&gt; · review &lt;b&gt;%7&lt;/b&gt;</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; · %2 · %3, ripetizione %4 · %5 · stato &lt;b&gt;%6&lt;/b&gt; · revisione &lt;b&gt;%7&lt;/b&gt;</translation>
    </message>
    <message>
        <source>unknown patient</source>
        <translation>paziente sconosciuto</translation>
    </message>
    <message>
        <source>No quality flags.</source>
        <translation>Nessuna segnalazione di qualità.</translation>
    </message>
    <message>
        <source>COP</source>
        <translation>COP</translation>
    </message>
    <message>
        <source>ML [%1] (right +)</source>
        <translation>ML [%1] (destra +)</translation>
    </message>
    <message>
        <source>AP [%1] (anterior +)</source>
        <translation>AP [%1] (anteriore +)</translation>
    </message>
    <message>
        <source>AP [%1]</source>
        <translation>AP [%1]</translation>
    </message>
    <message>
        <source>ML [%1]</source>
        <translation>ML [%1]</translation>
    </message>
    <message>
        <source>time [s]</source>
        <translation>tempo [s]</translation>
    </message>
    <message>
        <source>COM (%1)</source>
        <translation>COM (%1)</translation>
    </message>
    <message>
        <source>frequency [Hz]</source>
        <translation>frequenza [Hz]</translation>
    </message>
    <message>
        <source>AP</source>
        <translation>AP</translation>
    </message>
    <message>
        <source>ML</source>
        <translation>ML</translation>
    </message>
    <message>
        <source>Δt [s]</source>
        <translation>Δt [s]</translation>
    </message>
    <message>
        <source>trunk sway angle [°]</source>
        <translation>angolo di oscillazione del tronco [°]</translation>
    </message>
    <message>
        <source>No IMU was used in this trial.</source>
        <translation>In questa prova non è stata usata una IMU.</translation>
    </message>
    <message>
        <source>not compared</source>
        <translation>non confrontato</translation>
    </message>
    <message>
        <source>Norms: %1.</source>
        <translation>Valori normativi: %1.</translation>
    </message>
    <message>
        <source>Conventions of these results: %1</source>
        <translation>Convenzioni di questi risultati: %1</translation>
    </message>
    <message>
        <source>SwayLab plot</source>
        <translation>Grafico SwayLab</translation>
    </message>
    <message>
        <source>Review</source>
        <translation>Revisione</translation>
    </message>
    <message>
        <source>95 % ellipse: %1 %2</source>
        <translation>ellisse al 95 %: %1 %2</translation>
    </message>
    <message>
        <source>PSD [%1/Hz]</source>
        <translation>DSP [%1/Hz]</translation>
    </message>
    <message>
        <source>⟨Δr²⟩ [%1]</source>
        <translation>⟨Δr²⟩ [%1]</translation>
    </message>
    <message>
        <source>⚠ %1 (%2 sample(s) from %3 s)</source>
        <translation>⚠ %1 (%2 campione/i da %3 s)</translation>
    </message>
    <message>
        <source>⚠ %1 (%2 sample(s))</source>
        <translation>⚠ %1 (%2 campione/i)</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Nota</translation>
    </message>
    <message>
        <source>not computed</source>
        <translation>non calcolata</translation>
    </message>
    <message>
        <source>log–log fits (scaling exponents)</source>
        <translation>rette log–log (esponenti di scala)</translation>
    </message>
    <message>
        <source>critical point (linear fits)</source>
        <translation>punto critico (rette lineari)</translation>
    </message>
    <message>
        <source>Norm: median (P5–P95)</source>
        <translation>Norma: mediana (P5–P95)</translation>
    </message>
    <message>
        <source>Direction</source>
        <translation>Direzione</translation>
    </message>
    <message>
        <source>Reaction time [s]</source>
        <translation>Tempo di reazione [s]</translation>
    </message>
    <message>
        <source>Movement velocity [°/s]</source>
        <translation>Velocità del movimento [°/s]</translation>
    </message>
    <message>
        <source>Endpoint excursion [%]</source>
        <translation>Escursione finale [%]</translation>
    </message>
    <message>
        <source>Maximum excursion [%]</source>
        <translation>Escursione massima [%]</translation>
    </message>
    <message>
        <source>Directional control [%]</source>
        <translation>Controllo direzionale [%]</translation>
    </message>
    <message>
        <source>Composite (mean)</source>
        <translation>Composito (media)</translation>
    </message>
    <message>
        <source>Limits of stability: targets at the theoretical limits (8° anterior, 4.5° posterior, 8° to each side; Nashner 1993); NeuroCom's definitions of the measures. Quiet-stance measures, norms and the equilibrium score do not apply.</source>
        <translation>Limiti di stabilità: bersagli ai limiti teorici (8° anteriore, 4,5° posteriore, 8° per lato; Nashner 1993); definizioni NeuroCom delle misure. Le misure della stazione eretta quieta, le norme e il punteggio di equilibrio non si applicano.</translation>
    </message>
    <message>
        <source>Limits of stability: the COM path and the targets</source>
        <translation>Limiti di stabilità: il percorso del COM e i bersagli</translation>
    </message>
    <message>
        <source>Limits of stability</source>
        <translation>Limiti di stabilità</translation>
    </message>
    <message>
        <source>Clinical measures</source>
        <translation>Misure cliniche</translation>
    </message>
    <message>
        <source>All measures (research)</source>
        <translation>Tutte le misure (ricerca)</translation>
    </message>
    <message>
        <source>Every measure of every signal and COM method, with z-scores and ids</source>
        <translation>Ogni misura di ogni segnale e metodo del COM, con punteggi z e identificativi</translation>
    </message>
    <message>
        <source>Compared with the norm</source>
        <translation>Confronto con la norma</translation>
    </message>
    <message>
        <source>RT [s]</source>
        <translation>TR [s]</translation>
    </message>
    <message>
        <source>MVL [°/s]</source>
        <translation>VM [°/s]</translation>
    </message>
    <message>
        <source>EPE [%]</source>
        <translation>EPF [%]</translation>
    </message>
    <message>
        <source>MXE [%]</source>
        <translation>EM [%]</translation>
    </message>
    <message>
        <source>DCL [%]</source>
        <translation>CD [%]</translation>
    </message>
    <message>
        <source>This visit</source>
        <translation>Questa visita</translation>
    </message>
    <message>
        <source>critical point (log–log fits)</source>
        <translation>punto critico (rette log–log)</translation>
    </message>
</context>
<context>
    <name>swaylab::SettingsDialog</name>
    <message>
        <source>Settings</source>
        <translation>Impostazioni</translation>
    </message>
    <message>
        <source>Plate length (AP)</source>
        <translation>Lunghezza della pedana (AP)</translation>
    </message>
    <message>
        <source>Plate width (ML)</source>
        <translation>Larghezza della pedana (ML)</translation>
    </message>
    <message>
        <source>Origin offset AP</source>
        <translation>Scostamento dell'origine AP</translation>
    </message>
    <message>
        <source>Origin offset ML</source>
        <translation>Scostamento dell'origine ML</translation>
    </message>
    <message>
        <source>Origin offset down</source>
        <translation>Scostamento dell'origine verso il basso</translation>
    </message>
    <message>
        <source>Reverse the AP axis (board turned round)</source>
        <translation>Inverti l'asse AP (pedana girata)</translation>
    </message>
    <message>
        <source>Reverse the ML axis</source>
        <translation>Inverti l'asse ML</translation>
    </message>
    <message>
        <source>Serial port</source>
        <translation>Porta seriale</translation>
    </message>
    <message>
        <source>Plate length (AP):</source>
        <translation>Lunghezza della pedana (AP):</translation>
    </message>
    <message>
        <source>Plate width (ML):</source>
        <translation>Larghezza della pedana (ML):</translation>
    </message>
    <message>
        <source>Surface centre from the transducer origin, AP:</source>
        <translation>Centro della superficie dall'origine del trasduttore, AP:</translation>
    </message>
    <message>
        <source>… ML:</source>
        <translation>… ML:</translation>
    </message>
    <message>
        <source>… down (negative: origin below the surface):</source>
        <translation>… verso il basso (negativo: origine sotto la superficie):</translation>
    </message>
    <message>
        <source>Serial port:</source>
        <translation>Porta seriale:</translation>
    </message>
    <message>
        <source>Analysis preset</source>
        <translation>Preset di analisi</translation>
    </message>
    <message>
        <source>Ellipse</source>
        <translation>Ellisse</translation>
    </message>
    <message>
        <source>prediction (BDS norms)</source>
        <translation>predizione (norme BDS)</translation>
    </message>
    <message>
        <source>confidence (Prieto 1996)</source>
        <translation>confidenza (Prieto 1996)</translation>
    </message>
    <message>
        <source>χ²</source>
        <translation>χ²</translation>
    </message>
    <message>
        <source>COM method</source>
        <translation>Metodo del COM</translation>
    </message>
    <message>
        <source>Display units</source>
        <translation>Unità di visualizzazione</translation>
    </message>
    <message>
        <source>centimetres (cm, cm², cm/s)</source>
        <translation>centimetri (cm, cm², cm/s)</translation>
    </message>
    <message>
        <source>millimetres (mm, mm², mm/s)</source>
        <translation>millimetri (mm, mm², mm/s)</translation>
    </message>
    <message>
        <source>Preset:</source>
        <translation>Preset:</translation>
    </message>
    <message>
        <source>Ellipse:</source>
        <translation>Ellisse:</translation>
    </message>
    <message>
        <source>COM method:</source>
        <translation>Metodo del COM:</translation>
    </message>
    <message>
        <source>Display units:</source>
        <translation>Unità di visualizzazione:</translation>
    </message>
    <message>
        <source>Norms are compared only with results analysed with the norms' conventions (preset bds).</source>
        <translation>Il confronto con i valori normativi si fa solo con risultati analizzati con le loro convenzioni (preset bds).</translation>
    </message>
    <message>
        <source>Clinic header</source>
        <translation>Intestazione dell'ambulatorio</translation>
    </message>
    <message>
        <source>Examiner</source>
        <translation>Esaminatore</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Lingua</translation>
    </message>
    <message>
        <source>Speak the instructions (espeak-ng)</source>
        <translation>Leggi ad alta voce le istruzioni (espeak-ng)</translation>
    </message>
    <message>
        <source>Clinic header:</source>
        <translation>Intestazione dell'ambulatorio:</translation>
    </message>
    <message>
        <source>Examiner:</source>
        <translation>Esaminatore:</translation>
    </message>
    <message>
        <source>Language (next start):</source>
        <translation>Lingua (al prossimo avvio):</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>Dispositivi</translation>
    </message>
    <message>
        <source>Analysis</source>
        <translation>Analisi</translation>
    </message>
    <message>
        <source>Report and language</source>
        <translation>Referto e lingua</translation>
    </message>
    <message>
        <source>Body model</source>
        <translation>Modello corporeo</translation>
    </message>
    <message>
        <source>Brenière (COM height from body height)</source>
        <translation>Brenière (altezza del COM dalla statura)</translation>
    </message>
    <message>
        <source>segment table (Winter 2009)</source>
        <translation>tabella dei segmenti (Winter 2009)</translation>
    </message>
    <message>
        <source>Horizontal force offset</source>
        <translation>Offset della forza orizzontale</translation>
    </message>
    <message>
        <source>removed (its mean over the trial)</source>
        <translation>rimosso (la sua media nella prova)</translation>
    </message>
    <message>
        <source>kept as recorded</source>
        <translation>mantenuto come registrato</translation>
    </message>
    <message>
        <source>For the COM from the forces (zero point, instantaneous): a plate that is not zeroed reads a constant horizontal force, which integrated twice drifts without bound.</source>
        <translation>Per il COM dalle forze (punto zero, istantaneo): una pedana non azzerata legge una forza orizzontale costante, che integrata due volte deriva senza limite.</translation>
    </message>
    <message>
        <source>Body model:</source>
        <translation>Modello corporeo:</translation>
    </message>
    <message>
        <source>Horizontal force offset:</source>
        <translation>Offset della forza orizzontale:</translation>
    </message>
    <message>
        <source>Load cells front to back</source>
        <translation>Celle di carico, da davanti a dietro</translation>
    </message>
    <message>
        <source>Load cells left to right</source>
        <translation>Celle di carico, da sinistra a destra</translation>
    </message>
    <message>
        <source>IMU height above the ankle</source>
        <translation>Altezza dell'IMU sopra la caviglia</translation>
    </message>
    <message>
        <source>not set</source>
        <translation>non impostato</translation>
    </message>
    <message>
        <source>Serial device of this study, where the device does not declare them itself (protocol version 1):</source>
        <translation>Dispositivo seriale di questo studio, dove il dispositivo non li dichiara da sé (protocollo versione 1):</translation>
    </message>
    <message>
        <source>Load cells, front to back:</source>
        <translation>Celle di carico, da davanti a dietro:</translation>
    </message>
    <message>
        <source>Load cells, left to right:</source>
        <translation>Celle di carico, da sinistra a destra:</translation>
    </message>
    <message>
        <source>IMU height above the ankle:</source>
        <translation>Altezza dell'IMU sopra la caviglia:</translation>
    </message>
</context>
<context>
    <name>swaylab::TrendsView</name>
    <message>
        <source>Condition</source>
        <translation>Condizione</translation>
    </message>
    <message>
        <source>Measure</source>
        <translation>Misura</translation>
    </message>
    <message>
        <source>Trend across visits</source>
        <translation>Andamento nelle visite</translation>
    </message>
    <message>
        <source>Condition:</source>
        <translation>Condizione:</translation>
    </message>
    <message>
        <source>Measure:</source>
        <translation>Misura:</translation>
    </message>
    <message>
        <source>median of the visit</source>
        <translation>mediana della visita</translation>
    </message>
    <message>
        <source>change beyond the MDC</source>
        <translation>variazione oltre la MDC</translation>
    </message>
    <message>
        <source>visit</source>
        <translation>visita</translation>
    </message>
    <message>
        <source>Shaded: first visit ± MDC (%1 %2). %3</source>
        <translation>In ombra: prima visita ± MDC (%1 %2). %3</translation>
    </message>
</context>
</TS>