<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr" sourcelanguage="en">
<context>
    <name>Report</name>
    <message>
        <location filename="../../src/report/report.cpp" line="+40"/>
        <source>Rep</source>
        <translation>Rép.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Start</source>
        <translation>Début</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>End</source>
        <translation>Fin</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Peak velocity</source>
        <translation>Vitesse max.</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+35"/>
        <source>Mean velocity</source>
        <translation>Vitesse moyenne</translation>
    </message>
    <message>
        <location line="-34"/>
        <source>Range</source>
        <translation>Amplitude</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Peak power</source>
        <translation>Puissance max.</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+33"/>
        <source>Mean power</source>
        <translation>Puissance moyenne</translation>
    </message>
    <message>
        <location line="-32"/>
        <source>Concentric</source>
        <translation>Concentrique</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eccentric</source>
        <translation>Excentrique</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Under tension</source>
        <translation>Sous tension</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+24"/>
        <source>Velocity loss</source>
        <translation>Perte de vitesse</translation>
    </message>
    <message>
        <location line="-23"/>
        <source>Shot</source>
        <translation>Tir</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Draw start</source>
        <translation>Début de traction</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Anchor</source>
        <translation>Ancrage</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Release</source>
        <translation>Lâcher</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Holding</source>
        <translation>Tenue</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Draw</source>
        <translation>Traction</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Jerk RMS</source>
        <translation>Jerk RMS</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Smooth</source>
        <translation>Régulier</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Follow-through</source>
        <translation>Accompagnement</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Hand − bow</source>
        <translation>Main − arc</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Hold</source>
        <translation>Maintien</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Duration</source>
        <translation>Durée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Roll</source>
        <translation>Roulis</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pitch</source>
        <translation>Tangage</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Yaw</source>
        <translation>Lacet</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+21"/>
        <source>Counted</source>
        <translation>Compté(s)</translation>
    </message>
    <message>
        <location line="-20"/>
        <source>Steadiness</source>
        <translation>Stabilité</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cycle</source>
        <translation>Cycle</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+21"/>
        <source>Cadence</source>
        <translation>Cadence</translation>
    </message>
    <message>
        <location line="-17"/>
        <source>Reps</source>
        <translation>Répétitions</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Peak velocity loss</source>
        <translation>Perte de vitesse max.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Best mean velocity</source>
        <translation>Meilleure vitesse moyenne</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Last mean velocity</source>
        <translation>Dernière vitesse moyenne</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Time under tension</source>
        <translation>Temps sous tension</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shots</source>
        <translation>Tirs</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Smooth draws</source>
        <translation>Tractions régulières</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mean holding</source>
        <translation>Tenue moyenne</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bow clock offset</source>
        <translation>Décalage d&apos;horloge de l&apos;arc</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+44"/>
        <source>Holds</source>
        <translation>Maintiens</translation>
    </message>
    <message>
        <location line="-43"/>
        <source>Minimum hold</source>
        <translation>Maintien minimal</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Total hold time</source>
        <translation>Temps de maintien total</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Longest hold</source>
        <translation>Plus long maintien</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cadence per minute</source>
        <translation>Cadence par minute</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dominant frequency</source>
        <translation>Fréquence dominante</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mean cycle</source>
        <translation>Cycle moyen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cycle spread (SD)</source>
        <translation>Dispersion des cycles (écart type)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reaction time</source>
        <translation>Temps de réaction</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cycles</source>
        <translation>Cycles</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Velocity along the guide</source>
        <translation>Vitesse le long du guide</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Position along the guide</source>
        <translation>Position le long du guide</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Power</source>
        <translation>Puissance</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Acceleration off gravity, | |a| − g |</source>
        <translation>Écart d&apos;accélération à la pesanteur, | |a| − g |</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Jerk (smoothness)</source>
        <translation>Jerk (régularité)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Hand − bow acceleration (earth frame)</source>
        <translation>Accélération main − arc (repère terrestre)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Acceleration |a|</source>
        <translation>Accélération |a|</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cadence over time</source>
        <translation>Cadence au fil du temps</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Attitude (roll, pitch, yaw)</source>
        <translation>Attitude (roulis, tangage, lacet)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>roll</source>
        <translation>roulis</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>pitch</source>
        <translation>tangage</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>yaw</source>
        <translation>lacet</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>concentric</source>
        <translation>concentrique</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>eccentric</source>
        <translation>excentrique</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>draw</source>
        <translation>traction</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>holding</source>
        <translation>tenue</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>counted</source>
        <translation>compté</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>too short</source>
        <translation>trop court</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Weight training on a guided bar</source>
        <translation>Musculation sur barre guidée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Archery</source>
        <translation>Tir à l&apos;arc</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cyclic sport</source>
        <translation>Sport cyclique</translation>
    </message>
    <message>
        <location line="+72"/>
        <source>good</source>
        <translation>bonne</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>usable</source>
        <translation>utilisable</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>refused</source>
        <translation>refusée</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>true calibration (simulated session)</source>
        <translation>calibration vraie (session simulée)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>verdict not stated</source>
        <translation>verdict non indiqué</translation>
    </message>
    <message>
        <location line="+16"/>
        <location line="+2"/>
        <source>Coach&apos;s report</source>
        <translation>Rapport pour l&apos;entraîneur</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>not given</source>
        <translation>non renseigné</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>unknown</source>
        <translation>inconnu</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>none (readings used as they are)</source>
        <translation>aucune (lectures utilisées telles quelles)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Athlete</source>
        <translation>Athlète</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Date</source>
        <translation>Date</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Session</source>
        <translation>Session</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sensor</source>
        <translation>Capteur</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Calibration</source>
        <translation>Calibration</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Software</source>
        <translation>Logiciel</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Key figures</source>
        <translation>Chiffres clés</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Time (s)</source>
        <translation>Temps (s)</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>yes</source>
        <translation>oui</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>no</source>
        <translation>non</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Nothing found in this session.</source>
        <translation>Rien de trouvé dans cette session.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 more rows in the table file (geste protocol -o TABLE.csv).</source>
        <translation>%1 lignes de plus dans le fichier du tableau (geste protocol -o TABLEAU.csv).</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Smoothness: the jerk RMS over the last %1 s of the draw, lower is smoother; a draw is smooth up to %2 m/s³.</source>
        <translation>Régularité : le jerk RMS sur les %1 dernières secondes de la traction, plus il est bas plus la traction est régulière ; elle est régulière jusqu&apos;à %2 m/s³.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Warnings</source>
        <translation>Avertissements</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Made by %1 on %2.</source>
        <translation>Produit par %1 le %2.</translation>
    </message>
</context>
</TS>
