<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr" sourcelanguage="en">
<context>
    <name>ChannelGroups</name>
    <message>
        <location filename="../../ui/plot/channel_groups.cpp" line="+21"/>
        <source>Accelerometer</source>
        <translation>Accéléromètre</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Gyroscope</source>
        <translation>Gyroscope</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Magnetometer</source>
        <translation>Magnétomètre</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Supply</source>
        <translation>Alimentation</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../../ui/views/inspector_panel.cpp" line="+103"/>
        <source>—</source>
        <translation>—</translation>
    </message>
</context>
<context>
    <name>SessionSummary</name>
    <message>
        <location filename="../../ui/models/session_summary.cpp" line="+62"/>
        <source>1 channel</source>
        <translation>1 voie</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 channels</source>
        <translation>%1 voies</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>1 damaged row skipped</source>
        <translation>1 ligne endommagée ignorée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 damaged rows skipped</source>
        <translation>%1 lignes endommagées ignorées</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>1 warning</source>
        <translation>1 avertissement</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 warnings</source>
        <translation>%1 avertissements</translation>
    </message>
</context>
<context>
    <name>geste::app</name>
    <message>
        <location filename="../../ui/dialogs/about_dialog.cpp" line="+62"/>
        <source>About Geste workbench</source>
        <translation>À propos de l’atelier Geste</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&lt;b&gt;Geste workbench %1&lt;/b&gt;&lt;br&gt;Motion analysis for the accelerometer and magnetometer medallion.</source>
        <translation>&lt;b&gt;Atelier Geste %1&lt;/b&gt;&lt;br&gt;Analyse du mouvement pour le médaillon accéléromètre et magnétomètre.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Built on:</source>
        <translation>Construit sur :</translation>
    </message>
    <message>
        <location filename="../../ui/dialogs/session_dialogs.cpp" line="+24"/>
        <source>Open a session</source>
        <translation>Ouvrir une session</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Check that the file exists, that you may read it, and that its disk is still connected.</source>
        <translation>Vérifiez que le fichier existe, que vous pouvez le lire et que son disque est toujours connecté.</translation>
    </message>
    <message>
        <location line="-15"/>
        <source>Sessions (*.txt *.lvm *.csv *.tsv *.dat *.hdf5 *.h5);;BROAD trials (*.hdf5 *.h5);;All files (*)</source>
        <translation>Sessions (*.txt *.lvm *.csv *.tsv *.dat *.hdf5 *.h5);;Essais BROAD (*.hdf5 *.h5);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Geste reads NI text (.txt), LabVIEW .lvm and CSV sessions with one column per channel, and BROAD trials (HDF5: imu_acc, imu_gyr, imu_mag, opt_quat, movement). Open the file in a text editor at the line and column shown to see what is wrong. File &gt; Import reads files without a time column or channel names.</source>
        <translation>Geste lit les sessions en texte NI (.txt), LabVIEW .lvm et CSV à une colonne par voie, ainsi que les essais BROAD (HDF5 : imu_acc, imu_gyr, imu_mag, opt_quat, movement). Ouvrez le fichier dans un éditeur de texte à la ligne et à la colonne indiquées pour voir ce qui ne va pas. Fichier &gt; Importer lit les fichiers sans colonne de temps ni noms de voies.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The file was read, but its contents cannot be plotted. Check the file, or report it with the message above.</source>
        <translation>Le fichier a été lu, mais son contenu ne peut pas être tracé. Vérifiez le fichier, ou signalez-le avec le message ci-dessus.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>the session</source>
        <translation>la session</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Could not open the session</source>
        <translation>Impossible d’ouvrir la session</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Could not open %1.</source>
        <translation>Impossible d’ouvrir %1.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Skip damaged rows and open</source>
        <translation>Ignorer les lignes endommagées et ouvrir</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Leave out the rows that cannot be read, and open the rest. Each row left out is listed in the session&apos;s warnings.</source>
        <translation>Écarter les lignes illisibles et ouvrir le reste. Chaque ligne écartée figure dans les avertissements de la session.</translation>
    </message>
    <message>
        <location filename="../../ui/models/session_summary.cpp" line="-42"/>
        <source>NI text</source>
        <translation>Texte NI</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>LabVIEW LVM</source>
        <translation>LabVIEW LVM</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CSV</source>
        <translation>CSV</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Simulated</source>
        <translation>Simulée</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>irregular rate</source>
        <translation>cadence irrégulière</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>unknown duration</source>
        <translation>durée inconnue</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 min %2 s</source>
        <translation>%1 min %2 s</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 h %2 min</source>
        <translation>%1 h %2 min</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Untitled session</source>
        <translation>Session sans titre</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 — Geste workbench</source>
        <translation>%1 — Atelier Geste</translation>
    </message>
    <message>
        <location filename="../../ui/plot/channel_groups.cpp" line="+55"/>
        <location line="+4"/>
        <source>Value</source>
        <translation>Valeur</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Voltage</source>
        <translation>Tension</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Acceleration</source>
        <translation>Accélération</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Magnetic field</source>
        <translation>Champ magnétique</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Angle</source>
        <translation>Angle</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Angular rate</source>
        <translation>Vitesse angulaire</translation>
    </message>
    <message>
        <location filename="../../ui/plot/result_groups.cpp" line="+19"/>
        <source>Raw voltages</source>
        <translation>Tensions brutes</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Attitude angles</source>
        <translation>Angles d’attitude</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Calibrated acceleration</source>
        <translation>Accélération étalonnée</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Calibrated magnetic field</source>
        <translation>Champ magnétique étalonné</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Earth-frame acceleration</source>
        <translation>Accélération dans le repère terrestre</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Velocity and position</source>
        <translation>Vitesse et position</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Force and power</source>
        <translation>Force et puissance</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Angular rate and gyro bias</source>
        <translation>Vitesse angulaire et biais du gyroscope</translation>
    </message>
    <message>
        <location line="+129"/>
        <source>Angle (deg)</source>
        <translation>Angle (°)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Acceleration (m/s²)</source>
        <translation>Accélération (m/s²)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Attitude</source>
        <translation>Attitude</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+7"/>
        <source>roll</source>
        <translation>roulis</translation>
    </message>
    <message>
        <location line="-6"/>
        <location line="+7"/>
        <source>pitch</source>
        <translation>tangage</translation>
    </message>
    <message>
        <location line="-6"/>
        <location line="+7"/>
        <source>yaw</source>
        <translation>lacet</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>Orientation (fused)</source>
        <translation>Orientation (fusionnée)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Angle about the free axis</source>
        <translation>Angle autour de l’axe libre</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>θ</source>
        <translation>θ</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Earth-frame acceleration (gravity removed)</source>
        <translation>Accélération dans le repère terrestre (pesanteur retirée)</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+6"/>
        <location line="+5"/>
        <location line="+6"/>
        <source>north (x)</source>
        <translation>nord (x)</translation>
    </message>
    <message>
        <location line="-16"/>
        <location line="+6"/>
        <location line="+5"/>
        <location line="+6"/>
        <source>west (y)</source>
        <translation>ouest (y)</translation>
    </message>
    <message>
        <location line="-16"/>
        <location line="+6"/>
        <location line="+5"/>
        <location line="+6"/>
        <source>up (z)</source>
        <translation>haut (z)</translation>
    </message>
    <message>
        <location line="-14"/>
        <source>Velocity</source>
        <translation>Vitesse</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Velocity (m/s)</source>
        <translation>Vitesse (m/s)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Position</source>
        <translation>Position</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Position (m)</source>
        <translation>Position (m)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Force</source>
        <translation>Force</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Force (N)</source>
        <translation>Force (N)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Power</source>
        <translation>Puissance</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Power (W)</source>
        <translation>Puissance (W)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>power</source>
        <translation>puissance</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Calibrated acceleration (sensor frame)</source>
        <translation>Accélération étalonnée (repère du capteur)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>|G|</source>
        <translation>|G|</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>g = %1 m/s²</source>
        <translation>g = %1 m/s²</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Calibrated magnetic field (sensor frame)</source>
        <translation>Champ magnétique étalonné (repère du capteur)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Field (normalised)</source>
        <translation>Champ (normalisé)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>|H|</source>
        <translation>|H|</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>reference |H| = %1</source>
        <translation>|H| de référence = %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Angular rate (sensor frame)</source>
        <translation>Vitesse angulaire (repère du capteur)</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+6"/>
        <source>Angular rate (rad/s)</source>
        <translation>Vitesse angulaire (rad/s)</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Gyroscope bias estimate</source>
        <translation>Estimation du biais du gyroscope</translation>
    </message>
    <message>
        <location filename="../../ui/workbench_options.cpp" line="+26"/>
        <source>Geste workbench: open a recorded session and look at it.</source>
        <translation>Atelier Geste : ouvrir une session enregistrée et l’examiner.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Sample rate of a file without a time column [Hz].</source>
        <translation>Cadence d’un fichier sans colonne de temps [Hz].</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>HZ</source>
        <translation>HZ</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>One role per file column, e.g. time,ax,ay,az,hx,hy,hz,vcc (&apos;-&apos; skips a column).</source>
        <translation>Un rôle par colonne du fichier, p. ex. time,ax,ay,az,hx,hy,hz,vcc (« - » saute une colonne).</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>SPEC</source>
        <translation>SPEC</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Render the window to OUT.png once FILE is loaded, then exit.</source>
        <translation>Rendre la fenêtre dans OUT.png une fois FICHIER chargé, puis quitter.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>OUT.png</source>
        <translation>OUT.png</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Screenshot size.</source>
        <translation>Taille de la capture.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>WxH</source>
        <translation>LxH</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The session to open.</source>
        <translation>La session à ouvrir.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>[FILE]</source>
        <translation>[FICHIER]</translation>
    </message>
</context>
<context>
    <name>geste::app::About</name>
    <message>
        <location filename="../../ui/dialogs/about_dialog.cpp" line="-38"/>
        <source>%1 (built with %2)</source>
        <translation>%1 (construit avec %2)</translation>
    </message>
</context>
<context>
    <name>geste::app::AcquisitionController</name>
    <message>
        <location filename="../../ui/controllers/acquisition_controller.cpp" line="+232"/>
        <source>choose a source</source>
        <translation>choisissez une source</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the rate must be 0 (the source&apos;s own) to 1 MHz</source>
        <translation>la cadence doit être de 0 (celle de la source) à 1 MHz</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the block period must be above 0 and at most 1 s</source>
        <translation>la période de bloc doit être supérieure à 0 et d’au plus 1 s</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the speed must be 0 (as fast as possible) or more</source>
        <translation>la vitesse doit valoir 0 (le plus vite possible) ou plus</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the plots keep 1 to 600 s</source>
        <translation>les graphiques conservent de 1 à 600 s</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>The calibration changed: it applies from the next Start.</source>
        <translation>L’étalonnage a changé : il s’appliquera au prochain démarrage.</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>disconnect the source to change its settings</source>
        <translation>déconnectez la source pour modifier ses réglages</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Geste recordings</source>
        <translation>Enregistrements Geste</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>name the device, file or port to read in the box next to the source</source>
        <translation>indiquez l’appareil, le fichier ou le port à lire dans le champ à côté de la source</translation>
    </message>
    <message>
        <location line="+60"/>
        <source>serial number %1</source>
        <translation>numéro de série %1</translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>%n channel(s)</source>
        <translation>
            <numerusform>%n voie</numerusform>
            <numerusform>%n voies</numerusform>
        </translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>connect a source first</source>
        <translation>connectez d’abord une source</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>No calibration in use: only the volts are shown. Load, compute or choose one in the Calibration section, then start again.</source>
        <translation>Aucun étalonnage utilisé : seuls les volts sont affichés. Chargez, calculez ou choisissez-en un dans la section Étalonnage, puis relancez.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>No calibrated values: %1</source>
        <translation>Pas de valeurs étalonnées : %1</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>roll</source>
        <translation>roulis</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>pitch</source>
        <translation>tangage</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>yaw</source>
        <translation>lacet</translation>
    </message>
    <message>
        <location line="+55"/>
        <source>start the acquisition first</source>
        <translation>démarrez d’abord l’acquisition</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>cannot create the recordings&apos; folder (choose another one)</source>
        <translation>impossible de créer le dossier des enregistrements (choisissez-en un autre)</translation>
    </message>
</context>
<context>
    <name>geste::app::CalibrationController</name>
    <message>
        <location filename="../../ui/controllers/calibration_controller.cpp" line="+38"/>
        <source>Good</source>
        <translation>Bonne</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Usable</source>
        <translation>Utilisable</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Refused</source>
        <translation>Refusée</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>only %1 usable samples (%2 needed): record a longer, slower tumble</source>
        <translation>seulement %1 échantillons utilisables (%2 nécessaires) : enregistrez un retournement plus long et plus lent</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 % of the directions seen (%2 % wanted)</source>
        <translation>%1 % des directions vues (%2 % voulus)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the norm still varies by %1 % after calibration (%2 % allowed): the data do not fit the sensor model</source>
        <translation>la norme varie encore de %1 % après étalonnage (%2 % admis) : les données ne suivent pas le modèle du capteur</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the directions seen do not separate offset from scale (condition number %1): turn through every direction</source>
        <translation>les directions vues ne séparent pas l’offset de la sensibilité (conditionnement %1) : tournez dans toutes les directions</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the fit is not determined by the data</source>
        <translation>l’ajustement n’est pas déterminé par les données</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 % of the samples are off the earth&apos;s field (metal nearby?)</source>
        <translation>%1 % des échantillons s’écartent du champ terrestre (du métal à proximité ?)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 % of the samples set aside (moving %2 %, jolts %3 %): hold the sensor gently, turn it slowly</source>
        <translation>%1 % des échantillons écartés (mouvement %2 %, à-coups %3 %) : tenez le capteur doucement, tournez-le lentement</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 % of the samples set aside as magnetically disturbed</source>
        <translation>%1 % des échantillons écartés car perturbés magnétiquement</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the field changed by %1 % while the sensor was still (%2–%3 s; metal nearby?)</source>
        <translation>le champ a varié de %1 % alors que le capteur était immobile (%2–%3 s ; du métal à proximité ?)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>gravity and field are %1° apart where the site gives %2°: a wrong site, or metal nearby</source>
        <translation>la gravité et le champ font %1° entre eux là où le lieu donne %2° : un lieu erroné, ou du métal à proximité</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>+%1 points up</source>
        <translation>+%1 pointe vers le haut</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>+%1 points down</source>
        <translation>+%1 pointe vers le bas</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>turn the sensor so that %1</source>
        <translation>tournez le capteur pour que %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+14"/>
        <source> and </source>
        <translation> et </translation>
    </message>
    <message>
        <location line="-13"/>
        <source>%1, each 45° from the vertical</source>
        <translation>%1, chacun à 45° de la verticale</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1, each 55° from the vertical</source>
        <translation>%1, chacun à 55° de la verticale</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>the direction halfway between %1</source>
        <translation>la direction à mi-chemin entre %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>turn the sensor so that %1 points along the magnetic field (towards magnetic north, dipping like the local field)</source>
        <translation>tournez le capteur pour que %1 pointe le long du champ magnétique (vers le nord magnétique, incliné comme le champ local)</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Accelerometer</source>
        <translation>Accéléromètre</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Magnetometer</source>
        <translation>Magnétomètre</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 (%2): %3</source>
        <translation>%1 (%2) : %3</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>  • %1</source>
        <translation>  • %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>  → Calibrate away from metal.</source>
        <translation>  → Étalonnez loin de tout métal.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>  norm error (RMS): %1 % for a plain fit of every sample, %2 % for this calibration on the samples used</source>
        <translation>  erreur de norme (RMS) : %1 % pour un ajustement simple de tous les échantillons, %2 % pour cet étalonnage sur les échantillons retenus</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>  %1 of %2 samples used</source>
        <translation>  %1 échantillons retenus sur %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>  %1 % of the directions seen, %2 of %3 samples used</source>
        <translation>  %1 % des directions vues, %2 échantillons utilisés sur %3</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>  not seen: %1 — %2</source>
        <translation>  non vues : %1 — %2</translation>
    </message>
    <message>
        <location line="+187"/>
        <source>The sample calibration was removed: it is the simulated device&apos;s, not the one of %1. Choose this session&apos;s calibration.</source>
        <translation>L’étalonnage d’exemple a été retiré : c’est celui de l’appareil simulé, pas celui de %1. Choisissez l’étalonnage de cette session.</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>%1 is a bundled sample session, so the sample device&apos;s true calibration is used. Load, compute or choose your own calibration to replace it.</source>
        <translation>%1 est une session d’exemple fournie : l’étalonnage exact de l’appareil d’exemple est utilisé. Chargez, calculez ou choisissez votre propre étalonnage pour le remplacer.</translation>
    </message>
</context>
<context>
    <name>geste::app::CalibrationLibrary</name>
    <message>
        <location filename="../../ui/models/calibration_library.cpp" line="+40"/>
        <source>Good</source>
        <translation>Bonne</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Usable</source>
        <translation>Utilisable</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Refused</source>
        <translation>Refusée</translation>
    </message>
    <message>
        <location line="+115"/>
        <source>unreadable</source>
        <translation>illisible</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Date</source>
        <translation>Date</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Method</source>
        <translation>Méthode</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Verdict</source>
        <translation>Verdict</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>File</source>
        <translation>Fichier</translation>
    </message>
</context>
<context>
    <name>geste::app::CalibrationPanel</name>
    <message>
        <location filename="../../ui/views/calibration_panel.cpp" line="+57"/>
        <source>file</source>
        <translation>fichier</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>computed here</source>
        <translation>calculé ici</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>library</source>
        <translation>bibliothèque</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>sample</source>
        <translation>exemple</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>None needed: the readings are in physical units</source>
        <translation>Aucun nécessaire : les mesures sont en unités physiques</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>None: load, compute or choose one</source>
        <translation>Aucun : chargez-en, calculez-en ou choisissez-en un</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>from %1 (not saved)</source>
        <translation>à partir de %1 (non enregistré)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Load file…</source>
        <translation>Charger un fichier…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Compute…</source>
        <translation>Calculer…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop computing this calibration</source>
        <translation>Arrêter le calcul de cet étalonnage</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Use anyway</source>
        <translation>Utiliser quand même</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save to library</source>
        <translation>Enregistrer dans la bibliothèque</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save as…</source>
        <translation>Enregistrer sous…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Folder…</source>
        <translation>Dossier…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Use selected</source>
        <translation>Utiliser la sélection</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Use a calibration file (geste-calibration JSON, as geste calibrate writes)</source>
        <translation>Utiliser un fichier d’étalonnage (JSON geste-calibration, tel que l’écrit geste calibrate)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Ellipsoid (Eq. 6–7)</source>
        <translation>Ellipsoïde (éq. 6–7)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Extremum (Eq. 4–5)</source>
        <translation>Extremums (éq. 4–5)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Full 3×3 model</source>
        <translation>Modèle 3×3 complet</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How the calibration session is fitted: the ellipsoid suits a hand tumble; the extremum method needs each axis held up and down; the full model adds cross-axis terms</source>
        <translation>Comment la session d’étalonnage est ajustée : l’ellipsoïde convient à un retournement à la main ; la méthode des extremums demande chaque axe tenu vers le haut et vers le bas ; le modèle complet ajoute les termes croisés</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Compute a calibration from a calibration session (the sensor turned slowly through every direction)</source>
        <translation>Calculer un étalonnage à partir d’une session d’étalonnage (le capteur tourné lentement dans toutes les directions)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Use this refused calibration all the same: its angles will be wrong by as much as its residual says</source>
        <translation>Utiliser quand même cet étalonnage refusé : ses angles seront faux d’autant que l’indique son résidu</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Write this calibration into the calibration library</source>
        <translation>Écrire cet étalonnage dans la bibliothèque d’étalonnages</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Double-click a calibration to use it</source>
        <translation>Double-cliquez sur un étalonnage pour l’utiliser</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>From a calibration session:</source>
        <translation>À partir d’une session d’étalonnage :</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Library:</source>
        <translation>Bibliothèque :</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No calibration in this folder yet: save a computed one here, or choose another folder.</source>
        <translation>Pas encore d’étalonnage dans ce dossier : enregistrez-y un étalonnage calculé, ou choisissez un autre dossier.</translation>
    </message>
    <message>
        <location line="+38"/>
        <location line="+37"/>
        <source>In use: %1</source>
        <translation>Utilisé : %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1
Correct the file, or load, compute or choose another calibration.</source>
        <translation>%1
Corrigez le fichier, ou chargez, calculez ou choisissez un autre étalonnage.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Computing…</source>
        <translation>Calcul…</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>%1: %2</source>
        <translation>%1 : %2</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>Folder: %1</source>
        <translation>Dossier : %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Load a calibration</source>
        <translation>Charger un étalonnage</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Calibration files (*.json);;All files (*)</source>
        <translation>Fichiers d’étalonnage (*.json);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Compute a calibration from a session</source>
        <translation>Calculer un étalonnage à partir d’une session</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sessions (*.txt *.lvm *.csv);;All files (*)</source>
        <translation>Sessions (*.txt *.lvm *.csv);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Calibration library folder</source>
        <translation>Dossier de la bibliothèque d’étalonnages</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Save the calibration</source>
        <translation>Enregistrer l’étalonnage</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Calibration files (*.json)</source>
        <translation>Fichiers d’étalonnage (*.json)</translation>
    </message>
</context>
<context>
    <name>geste::app::ChannelChartView</name>
    <message>
        <location filename="../../ui/views/channel_chart_view.cpp" line="+59"/>
        <location line="+160"/>
        <source>Time (s)</source>
        <translation>Temps (s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time (min:s)</source>
        <translation>Temps (min:s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time (h:min:s)</source>
        <translation>Temps (h:min:s)</translation>
    </message>
</context>
<context>
    <name>geste::app::CursorOverlay</name>
    <message>
        <location filename="../../ui/views/cursor_overlay.cpp" line="+210"/>
        <source>A</source>
        <translation>A</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>B</source>
        <translation>B</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>t = %1 s</source>
        <translation>t = %1 s</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 = %2</source>
        <translation>%1 = %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 = %2 %3</source>
        <translation>%1 = %2 %3</translation>
    </message>
</context>
<context>
    <name>geste::app::ExportController</name>
    <message>
        <location filename="../../ui/controllers/export_controller.cpp" line="+109"/>
        <source>Geste workbench</source>
        <translation>Atelier Geste</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 — raw channels</source>
        <translation>%1 — voies brutes</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>TRIAD</source>
        <translation>TRIAD</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Wahba</source>
        <translation>Wahba</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>static mode, %1</source>
        <translation>mode statique, %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>dynamic mode, free axis %1</source>
        <translation>mode dynamique, axe libre %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1, low-pass %2 Hz</source>
        <translation>%1, passe-bas %2 Hz</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Export the plots</source>
        <translation>Exporter les graphiques</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>PNG image (*.png)</source>
        <translation>Image PNG (*.png)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>SVG drawing (*.svg)</source>
        <translation>Dessin SVG (*.svg)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PDF document (*.pdf)</source>
        <translation>Document PDF (*.pdf)</translation>
    </message>
</context>
<context>
    <name>geste::app::ExportCurves</name>
    <message>
        <location filename="../../ui/export/export_curves.cpp" line="+118"/>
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
        <source>Earth-frame acceleration, north</source>
        <translation>Accélération terrestre, nord</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Earth-frame acceleration, west</source>
        <translation>Accélération terrestre, ouest</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Earth-frame acceleration, up</source>
        <translation>Accélération terrestre, haut</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Velocity, north</source>
        <translation>Vitesse, nord</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Velocity, west</source>
        <translation>Vitesse, ouest</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Velocity, up</source>
        <translation>Vitesse, haut</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Position, north</source>
        <translation>Position, nord</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Position, west</source>
        <translation>Position, ouest</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Position, up</source>
        <translation>Position, haut</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Force, north</source>
        <translation>Force, nord</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Force, west</source>
        <translation>Force, ouest</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Force, up</source>
        <translation>Force, haut</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Power</source>
        <translation>Puissance</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Field along the free axis, deviation</source>
        <translation>Champ le long de l’axe libre, écart</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Angle about the free axis</source>
        <translation>Angle autour de l’axe libre</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Quaternion, w</source>
        <translation>Quaternion, w</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Quaternion, x</source>
        <translation>Quaternion, x</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Quaternion, y</source>
        <translation>Quaternion, y</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Quaternion, z</source>
        <translation>Quaternion, z</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Moving (flag)</source>
        <translation>En mouvement (indicateur)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Magnetic disturbance (flag)</source>
        <translation>Perturbation magnétique (indicateur)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No attitude (flag)</source>
        <translation>Pas d’attitude (indicateur)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Unconstrained (flag)</source>
        <translation>Hors contrainte (indicateur)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reliable (flag)</source>
        <translation>Fiable (indicateur)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Low-passed (flag)</source>
        <translation>Filtré passe-bas (indicateur)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Gravity norm error</source>
        <translation>Erreur de norme de la pesanteur</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Field norm error</source>
        <translation>Erreur de norme du champ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dip angle error</source>
        <translation>Erreur d’inclinaison</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Calibrated acceleration, x</source>
        <translation>Accélération étalonnée, x</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Calibrated acceleration, y</source>
        <translation>Accélération étalonnée, y</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Calibrated acceleration, z</source>
        <translation>Accélération étalonnée, z</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Calibrated acceleration, norm</source>
        <translation>Accélération étalonnée, norme</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Calibrated field, x</source>
        <translation>Champ étalonné, x</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Calibrated field, y</source>
        <translation>Champ étalonné, y</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Calibrated field, z</source>
        <translation>Champ étalonné, z</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Calibrated field, norm</source>
        <translation>Champ étalonné, norme</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Raw channel %1</source>
        <translation>Voie brute %1</translation>
    </message>
</context>
<context>
    <name>geste::app::ExportDialog</name>
    <message>
        <location filename="../../ui/dialogs/export_dialog.cpp" line="+32"/>
        <source>&amp;Whole session</source>
        <translation>&amp;Toute la session</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Describe the run first (calibration, filter, site, software version)</source>
        <translation>&amp;Décrire le calcul en tête (étalonnage, filtre, lieu, version du logiciel)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Export data</source>
        <translation>Exporter les données</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 [%2] — %3</source>
        <translation>%1 [%2] — %3</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;Default columns</source>
        <translation>Colonnes par &amp;défaut</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The columns geste attitude or geste dynamic writes</source>
        <translation>Les colonnes qu’écrit geste attitude ou geste dynamic</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;All</source>
        <translation>&amp;Toutes</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;None</source>
        <translation>&amp;Aucune</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Curves</source>
        <translation>Courbes</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Selected &amp;range: %1 s to %2 s</source>
        <translation>&amp;Intervalle sélectionné : de %1 s à %2 s</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Selected &amp;range (select one on the plots first)</source>
        <translation>&amp;Intervalle sélectionné (sélectionnez-en un sur les graphiques d’abord)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Time span</source>
        <translation>Étendue</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>CSV, comma and decimal point (as geste writes it)</source>
        <translation>CSV, virgule et point décimal (comme l’écrit geste)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>CSV for Excel in French: semicolon and decimal comma</source>
        <translation>CSV pour Excel en français : point-virgule et virgule décimale</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>MATLAB / Octave (.mat)</source>
        <translation>MATLAB / Octave (.mat)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Nothing has been processed yet</source>
        <translation>Rien n’a encore été calculé</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Browse…</source>
        <translation>&amp;Parcourir…</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;Format:</source>
        <translation>&amp;Format :</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;File:</source>
        <translation>&amp;Fichier :</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;Export</source>
        <translation>&amp;Exporter</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>Export to</source>
        <translation>Exporter vers</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>MATLAB files (*.mat)</source>
        <translation>Fichiers MATLAB (*.mat)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CSV files (*.csv)</source>
        <translation>Fichiers CSV (*.csv)</translation>
    </message>
</context>
<context>
    <name>geste::app::FailureBanner</name>
    <message>
        <location filename="../../ui/views/failure_banner.cpp" line="+32"/>
        <source>Hide this message</source>
        <translation>Masquer ce message</translation>
    </message>
</context>
<context>
    <name>geste::app::FeedbackController</name>
    <message>
        <location filename="../../ui/controllers/feedback_controller.cpp" line="+112"/>
        <source>Open a session first.</source>
        <translation>Ouvrez d’abord une session.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Choose a calibration: the medallion&apos;s channels are voltages.</source>
        <translation>Choisissez un étalonnage : les voies du médaillon sont des tensions.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fix the rules first.</source>
        <translation>Corrigez d’abord les règles.</translation>
    </message>
</context>
<context>
    <name>geste::app::FeedbackView</name>
    <message>
        <location filename="../../ui/views/feedback_view.cpp" line="+36"/>
        <source>tone</source>
        <translation>son</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>sonify stop</source>
        <translation>arrêt de la sonification</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>sonify</source>
        <translation>sonifier</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>flash</source>
        <translation>flash</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>marker</source>
        <translation>repère</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1 ns</source>
        <translation>%1 ns</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 µs</source>
        <translation>%1 µs</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Load…</source>
        <translation>&amp;Charger…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Save…</source>
        <translation>&amp;Enregistrer…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Run over the &amp;session</source>
        <translation>Appliquer à la &amp;session</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop this run; the decisions shown stay</source>
        <translation>Arrêter cette exécution ; les décisions affichées restent</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Test tone</source>
        <translation>&amp;Tester le son</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>(edited)</source>
        <translation>(modifié)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The rule sets that ship with Geste</source>
        <translation>Les jeux de règles fournis avec Geste</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Read a rule set file (JSON)</source>
        <translation>Lire un fichier de règles (JSON)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Write these rules to a file, as a preset or for the project</source>
        <translation>Écrire ces règles dans un fichier, comme préréglage ou pour le projet</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Feed the opened session to the rules block by block, as a live stream would, and list what they decide</source>
        <translation>Passer la session ouverte aux règles bloc par bloc, comme le ferait un flux en direct, et lister leurs décisions</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Running the rules…</source>
        <translation>Application des règles…</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>time
[s]</source>
        <translation>temps
[s]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>action</source>
        <translation>action</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>rule / label</source>
        <translation>règle / libellé</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>value</source>
        <translation>valeur</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>pitch
[Hz]</source>
        <translation>hauteur
[Hz]</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Click a decision: cursor A goes to its sample</source>
        <translation>Cliquez sur une décision : le curseur A se place sur son échantillon</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The rule whose tone Test tone plays</source>
        <translation>La règle dont le bouton de test fait entendre le son</translation>
    </message>
    <message numerus="yes">
        <location line="+74"/>
        <source>%n rule(s), valid</source>
        <translation>
            <numerusform>%n règle, valide</numerusform>
            <numerusform>%n règles, valides</numerusform>
        </translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Play the chosen rule&apos;s tone</source>
        <translation>Jouer le son de la règle choisie</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No rule of this set has a tone</source>
        <translation>Aucune règle de ce jeu n’a de son</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Run the rules to see their decisions and how long each took.</source>
        <translation>Exécutez les règles pour voir leurs décisions et la durée de chacune.</translation>
    </message>
    <message numerus="yes">
        <location line="+23"/>
        <source>%n decision(s) over %1 samples in %2 blocks.</source>
        <translation>
            <numerusform>%n décision sur %1 échantillons en %2 blocs.</numerusform>
            <numerusform>%n décisions sur %1 échantillons en %2 blocs.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Sample arrival → decision: p50 %1, p99 %2 (max %3)</source>
        <translation>Arrivée de l’échantillon → décision : p50 %1, p99 %2 (max %3)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Block arrival → processed: p50 %1, p99 %2</source>
        <translation>Arrivée du bloc → traité : p50 %1, p99 %2</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Read a rule set</source>
        <translation>Lire un jeu de règles</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rule sets (*.json);;All files (*)</source>
        <translation>Jeux de règles (*.json);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Save the rule set</source>
        <translation>Enregistrer le jeu de règles</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rule sets (*.json)</source>
        <translation>Jeux de règles (*.json)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Rules written to %1</source>
        <translation>Règles écrites dans %1</translation>
    </message>
</context>
<context>
    <name>geste::app::GesturesDialog</name>
    <message>
        <location filename="../../ui/dialogs/gestures_dialog.cpp" line="+19"/>
        <source>Mouse wheel over a chart</source>
        <translation>Molette sur un graphique</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Zoom the time axis around the pointer (every chart follows)</source>
        <translation>Zoomer l’axe du temps autour du pointeur (tous les graphiques suivent)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shift + mouse wheel</source>
        <translation>Maj + molette</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Zoom this chart&apos;s value axis around the pointer</source>
        <translation>Zoomer l’axe des valeurs de ce graphique autour du pointeur</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Left drag on a chart</source>
        <translation>Glisser avec le bouton gauche</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Zoom into the span drawn</source>
        <translation>Zoomer sur l’intervalle tracé</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Right or middle drag</source>
        <translation>Glisser avec le bouton droit ou du milieu</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Pan the time axis</source>
        <translation>Déplacer l’axe du temps</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Horizontal wheel, trackpad swipe</source>
        <translation>Molette horizontale, balayage du pavé tactile</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Pan</source>
        <translation>Déplacer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Click on a chart</source>
        <translation>Clic sur un graphique</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Place cursor A there</source>
        <translation>Y placer le curseur A</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ctrl + click</source>
        <translation>Ctrl + clic</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Place cursor B there</source>
        <translation>Y placer le curseur B</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Drag a cursor</source>
        <translation>Glisser un curseur</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Move it</source>
        <translation>Le déplacer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shift + left drag</source>
        <translation>Maj + glisser à gauche</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Select a range (its statistics in the Inspector)</source>
        <translation>Sélectionner un intervalle (ses statistiques dans l’inspecteur)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Click a legend entry</source>
        <translation>Clic sur une entrée de la légende</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Hide or show that curve</source>
        <translation>Masquer ou afficher cette courbe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Left, Right (on a chart)</source>
        <translation>Gauche, Droite (sur un graphique)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pan by a tenth of the view</source>
        <translation>Déplacer d’un dixième de la vue</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>+, − (on a chart)</source>
        <translation>+, − (sur un graphique)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Zoom in, out</source>
        <translation>Zoomer, dézoomer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Drag in the overview strip</source>
        <translation>Glisser dans la bande d’aperçu</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Move the view; a press outside the frame centres it there</source>
        <translation>Déplacer la vue ; un clic hors du cadre l’y centre</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Wheel over the overview strip</source>
        <translation>Molette sur la bande d’aperçu</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Zoom</source>
        <translation>Zoomer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Drop a file on the window</source>
        <translation>Déposer un fichier sur la fenêtre</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Open it</source>
        <translation>L’ouvrir</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Keyboard and mouse</source>
        <translation>Clavier et souris</translation>
    </message>
    <message>
        <location line="+8"/>
        <source> or </source>
        <translation> ou </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Gesture or key</source>
        <translation>Geste ou touche</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>What it does</source>
        <translation>Effet</translation>
    </message>
</context>
<context>
    <name>geste::app::ImportController</name>
    <message>
        <location filename="../../ui/controllers/import_controller.cpp" line="+32"/>
        <source>Import a session</source>
        <translation>Importer une session</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>This file has no time column and its header gives no sample rate. Give the rate at which it was recorded, check the columns, then open it.</source>
        <translation>Ce fichier n’a pas de colonne de temps et son en-tête ne donne pas de cadence. Indiquez la cadence d’enregistrement, vérifiez les colonnes, puis ouvrez-le.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&amp;%1 %2 — %3</source>
        <translation>&amp;%1 %2 — %3</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 %2 — %3</source>
        <translation>%1 %2 — %3</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>No recent sessions</source>
        <translation>Aucune session récente</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Clear the list</source>
        <translation>&amp;Vider la liste</translation>
    </message>
</context>
<context>
    <name>geste::app::ImportDialog</name>
    <message>
        <location filename="../../ui/dialogs/import_dialog.cpp" line="+28"/>
        <source>NI text</source>
        <translation>Texte NI</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>LabVIEW .lvm</source>
        <translation>LabVIEW .lvm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CSV</source>
        <translation>CSV</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>tab</source>
        <translation>tabulation</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>semicolon ;</source>
        <translation>point-virgule ;</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+105"/>
        <source>comma ,</source>
        <translation>virgule ,</translation>
    </message>
    <message>
        <location line="-103"/>
        <source>spaces</source>
        <translation>espaces</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>column %1</source>
        <translation>colonne %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>column %1, “%2”</source>
        <translation>colonne %1, « %2 »</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 (named so)</source>
        <translation>%1 (nommée ainsi)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 (date-times)</source>
        <translation>%1 (dates et heures)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 (rises by a constant step)</source>
        <translation>%1 (croît d’un pas constant)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 (LabVIEW X values)</source>
        <translation>%1 (valeurs X de LabVIEW)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>from the header (X0 and Delta_X)</source>
        <translation>d’après l’en-tête (X0 et Delta_X)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>none</source>
        <translation>aucune</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Import %1</source>
        <translation>Importer %1</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Detected mapping</source>
        <translation>Correspondance détectée</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Give every column the role the reader detected</source>
        <translation>Donner à chaque colonne le rôle détecté par le lecteur</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>This file cannot be read: %1</source>
        <translation>Ce fichier ne peut pas être lu : %1</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Format:</source>
        <translation>Format :</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Encoding:</source>
        <translation>Encodage :</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 (with a byte-order mark)</source>
        <translation>%1 (avec indicateur d’ordre des octets)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Delimiter:</source>
        <translation>Séparateur :</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Decimal separator:</source>
        <translation>Séparateur décimal :</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>point .</source>
        <translation>point .</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Header:</source>
        <translation>En-tête :</translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>%n line(s) of metadata, names on line %1, data from line %2</source>
        <translation>
            <numerusform>%n ligne de métadonnées, noms à la ligne %1, données à partir de la ligne %2</numerusform>
            <numerusform>%n lignes de métadonnées, noms à la ligne %1, données à partir de la ligne %2</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>no names row, data from line %1</source>
        <translation>pas de ligne de noms, données à partir de la ligne %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time column:</source>
        <translation>Colonne de temps :</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>unknown: give it below</source>
        <translation>inconnue : indiquez-la ci-dessous</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>irregular (the file&apos;s own times are used)</source>
        <translation>irrégulière (les temps du fichier sont utilisés)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Rate:</source>
        <translation>Cadence :</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Names:</source>
        <translation>Noms :</translation>
    </message>
    <message>
        <location line="+7"/>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not given</source>
        <translation>non indiquée</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The sample rate of a file without a time column (the CLI&apos;s --rate)</source>
        <translation>La cadence d’un fichier sans colonne de temps (--rate de la ligne de commande)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Sample rate:</source>
        <translation>Cadence :</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Column %1</source>
        <translation>Colonne %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Role</source>
        <translation>Rôle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>line %1</source>
        <translation>ligne %1</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Recognised from the column&apos;s name</source>
        <translation>Reconnue d’après le nom de la colonne</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Not recognised by name: check it</source>
        <translation>Non reconnue par son nom : vérifiez-la</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>In the file: %1</source>
        <translation>Dans le fichier : %1</translation>
    </message>
    <message>
        <location line="+58"/>
        <source>The file cannot be read.</source>
        <translation>Le fichier ne peut pas être lu.</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>No column is the time and the file gives no rate: give the sample rate.</source>
        <translation>Aucune colonne n’est le temps et le fichier ne donne pas de cadence : indiquez la cadence.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>needed: no column is the time</source>
        <translation>nécessaire : aucune colonne n’est le temps</translation>
    </message>
</context>
<context>
    <name>geste::app::InspectorPanel</name>
    <message>
        <location filename="../../ui/views/inspector_panel.cpp" line="-47"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <location line="+96"/>
        <source>Cursors A / B</source>
        <translation>Curseurs A / B</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+27"/>
        <source>Curve</source>
        <translation>Courbe</translation>
    </message>
    <message>
        <location line="-27"/>
        <location line="+125"/>
        <source>A</source>
        <translation>A</translation>
    </message>
    <message>
        <location line="-125"/>
        <location line="+126"/>
        <source>B</source>
        <translation>B</translation>
    </message>
    <message>
        <location line="-126"/>
        <source>B − A</source>
        <translation>B − A</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Place A</source>
        <translation>Placer A</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Put cursor A in the middle of the view (or click a chart; key A)</source>
        <translation>Placer le curseur A au milieu de la vue (ou cliquer sur un graphique ; touche A)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Place B</source>
        <translation>Placer B</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Put cursor B in the middle of the view (or Ctrl+click a chart; key B)</source>
        <translation>Placer le curseur B au milieu de la vue (ou Ctrl+clic sur un graphique ; touche B)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Clear</source>
        <translation>Effacer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Remove both cursors and the selected range</source>
        <translation>Retirer les deux curseurs et l’intervalle sélectionné</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Range statistics</source>
        <translation>Statistiques de l’intervalle</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Mean</source>
        <translation>Moyenne</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>σ</source>
        <translation>σ</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Min</source>
        <translation>Min</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Max</source>
        <translation>Max</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>RMS</source>
        <translation>RMS</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Standard deviation of the samples (divisor n, as numpy&apos;s std)</source>
        <translation>Écart-type des échantillons (diviseur n, comme std de numpy)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Select A–B</source>
        <translation>Sélectionner A–B</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Select the range between cursors A and B</source>
        <translation>Sélectionner l’intervalle entre les curseurs A et B</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Clear range</source>
        <translation>Effacer l’intervalle</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Medallion</source>
        <translation>Médaillon</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Markers</source>
        <translation>Repères</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Add</source>
        <translation>Ajouter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Add a marker at cursor A, or in the middle of the view (key M)</source>
        <translation>Ajouter un repère au curseur A, ou au milieu de la vue (touche M)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rename</source>
        <translation>Renommer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Delete</source>
        <translation>Supprimer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Go to</source>
        <translation>Aller à</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Centre the plots on the marker and put cursor A on it</source>
        <translation>Centrer les graphiques sur le repère et y placer le curseur A</translation>
    </message>
    <message>
        <location line="+47"/>
        <source>Click a chart to place cursor A, Ctrl+click for B; drag a cursor to move it.</source>
        <translation>Cliquez sur un graphique pour placer le curseur A, Ctrl+clic pour B ; faites glisser un curseur pour le déplacer.</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+1"/>
        <source>%1 %2 s</source>
        <translation>%1 %2 s</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Δt %1 s (%2 Hz)</source>
        <translation>Δt %1 s (%2 Hz)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Δt %1 s</source>
        <translation>Δt %1 s</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Shift+drag on a chart, or place A and B and press Select A–B.</source>
        <translation>Maj+glisser sur un graphique, ou placez A et B puis appuyez sur Sélectionner A–B.</translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>%1 s to %2 s · %3 s · %n samples</source>
        <translation>
            <numerusform>de %1 s à %2 s · %3 s · %n échantillon</numerusform>
            <numerusform>de %1 s à %2 s · %3 s · %n échantillons</numerusform>
        </translation>
    </message>
    <message>
        <location line="+36"/>
        <source>No attitude: the medallion turns once the session has a result (a calibration, and no failure above the plots).</source>
        <translation>Pas d’attitude : le médaillon tourne dès que la session a un résultat (un étalonnage, et aucun échec au-dessus des graphiques).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Place cursor A to see the attitude at that time.</source>
        <translation>Placez le curseur A pour voir l’attitude à cet instant.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No attitude at %1 s.</source>
        <translation>Pas d’attitude à %1 s.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Attitude at %1 s</source>
        <translation>Attitude à %1 s</translation>
    </message>
</context>
<context>
    <name>geste::app::LanguageController</name>
    <message>
        <location filename="../../ui/controllers/language_controller.cpp" line="+108"/>
        <source>Geste workbench</source>
        <translation>Atelier Geste</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Language</source>
        <translation>&amp;Langue</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Follow the &amp;system</source>
        <translation>Suivre le &amp;système</translation>
    </message>
</context>
<context>
    <name>geste::app::LiveChart</name>
    <message>
        <location filename="../../ui/views/live_chart.cpp" line="+71"/>
        <source>Time (s)</source>
        <translation>Temps (s)</translation>
    </message>
</context>
<context>
    <name>geste::app::LivePanel</name>
    <message>
        <location filename="../../ui/views/live_panel.cpp" line="+31"/>
        <source>Simulator (no hardware)</source>
        <translation>Simulateur (sans matériel)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Replay of a session</source>
        <translation>Relecture d’une session</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>LabJack U6 / U3 (USB)</source>
        <translation>LabJack U6 / U3 (USB)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>NI-DAQmx device</source>
        <translation>Périphérique NI-DAQmx</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Serial board (USB-CDC, UART)</source>
        <translation>Carte série (USB-CDC, UART)</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>unknown</source>
        <translation>inconnu</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Browse…</source>
        <translation>Parcourir…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Choose the session to replay</source>
        <translation>Choisir la session à rejouer</translation>
    </message>
    <message>
        <location line="+5"/>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the source&apos;s own</source>
        <translation>celle de la source</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scans per second of every channel (0: the source&apos;s own; a replay: the file&apos;s)</source>
        <translation>Balayages par seconde de chaque voie (0 : cadence propre de la source ; en relecture : celle du fichier)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Block period: how long a sample may wait in the device before it is read (shorter: less latency, more overhead)</source>
        <translation>Période de bloc : temps qu’un échantillon peut attendre dans l’appareil avant d’être lu (plus courte : moins de latence, plus de surcoût)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source> ×</source>
        <translation> ×</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>as fast as possible</source>
        <translation>aussi vite que possible</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The simulator and a replay: times real time (0: as fast as possible)</source>
        <translation>Simulateur et relecture : multiple du temps réel (0 : aussi vite que possible)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Source</source>
        <translation>Source</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+72"/>
        <source>Rate</source>
        <translation>Cadence</translation>
    </message>
    <message>
        <location line="-70"/>
        <source>Block</source>
        <translation>Bloc</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Speed</source>
        <translation>Vitesse</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+267"/>
        <source>Connect</source>
        <translation>Connecter</translation>
    </message>
    <message>
        <location line="-265"/>
        <source>Start</source>
        <translation>Démarrer</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stop</source>
        <translation>Arrêter</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+265"/>
        <source>Record</source>
        <translation>Enregistrer</translation>
    </message>
    <message>
        <location line="-263"/>
        <source>Record from now into a new session of the recordings&apos; folder (its name is the date; no file is ever overwritten)</source>
        <translation>Enregistrer dès maintenant dans une nouvelle session du dossier des enregistrements (nommée d’après la date ; aucun fichier n’est jamais écrasé)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open recording</source>
        <translation>Ouvrir l’enregistrement</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open the last recording in the analysis view</source>
        <translation>Ouvrir le dernier enregistrement dans la vue d’analyse</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Folder…</source>
        <translation>Dossier…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Choose where recordings go</source>
        <translation>Choisir où vont les enregistrements</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Recordings:</source>
        <translation>Enregistrements :</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Volts (V)</source>
        <translation>Volts (V)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Calibrated acceleration (m/s²)</source>
        <translation>Accélération étalonnée (m/s²)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Calibrated magnetic field (normalised)</source>
        <translation>Champ magnétique étalonné (normalisé)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Angles (deg)</source>
        <translation>Angles (°)</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Dropped</source>
        <translation>Perdus</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Buffer</source>
        <translation>Tampon</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Latency p99</source>
        <translation>Latence p99</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Recording</source>
        <translation>Enregistrement</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Disk free</source>
        <translation>Espace disque libre</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Live attitude</source>
        <translation>Attitude en direct</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Counters</source>
        <translation>Compteurs</translation>
    </message>
    <message>
        <location line="+70"/>
        <source>The stream ended: %1</source>
        <translation>Le flux s’est arrêté : %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Recorded %1 (end: %2). Open it in the analysis view with &quot;Open recording&quot;.</source>
        <translation>%1 enregistré (fin : %2). Ouvrez-le dans la vue d’analyse avec « Ouvrir l’enregistrement ».</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>The simulated movement</source>
        <translation>Le mouvement simulé</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>Replay a session</source>
        <translation>Relire une session</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sessions (*.txt *.lvm *.csv);;All files (*)</source>
        <translation>Sessions (*.txt *.lvm *.csv);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Recordings&apos; folder</source>
        <translation>Dossier des enregistrements</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Disconnect</source>
        <translation>Déconnecter</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Stop recording</source>
        <translation>Arrêter l’enregistrement</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Not connected</source>
        <translation>Non connecté</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Connecting…</source>
        <translation>Connexion…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Connected: %1</source>
        <translation>Connecté : %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Running: %1</source>
        <translation>En cours : %1</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Roll %1°
Pitch %2°
Yaw %3°</source>
        <translation>Roulis %1°
Tangage %2°
Lacet %3°</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Roll —
Pitch —
Yaw —</source>
        <translation>Roulis —
Tangage —
Lacet —</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Stillness: not known yet</source>
        <translation>Immobilité : pas encore connue</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Still</source>
        <translation>Immobile</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Moving</source>
        <translation>En mouvement</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 Hz (set %2 Hz)</source>
        <translation>%1 Hz (réglée à %2 Hz)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>— (set %1 Hz)</source>
        <translation>— (réglée à %1 Hz)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 samples</source>
        <translation>%1 échantillons</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>device or link: %1 · recorder&apos;s buffer: %2 · display only: %3</source>
        <translation>appareil ou liaison : %1 · tampon de l’enregistreur : %2 · affichage seul : %3</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 · %2
%3</source>
        <translation>%1 · %2
%3</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>off (last %2)
%1</source>
        <translation>arrêté (dernier : %2)
%1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>off</source>
        <translation>désactivé</translation>
    </message>
</context>
<context>
    <name>geste::app::MainWindow</name>
    <message>
        <location filename="../../ui/views/main_window.cpp" line="+128"/>
        <source>Geste workbench</source>
        <translation>Atelier Geste</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>Language: %1</source>
        <translation>Langue : %1</translation>
    </message>
    <message>
        <location line="+133"/>
        <source>Session, calibration and processing</source>
        <translation>Session, étalonnage et calcul</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Inspector</source>
        <translation>Inspecteur</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Overview</source>
        <translation>Vue d’ensemble</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Stop reading this file</source>
        <translation>Arrêter la lecture de ce fichier</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Stop this processing run; the curves shown stay</source>
        <translation>Arrêter ce calcul ; les courbes affichées restent</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Processing…</source>
        <translation>Calcul…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stop the export: nothing is written</source>
        <translation>Arrêter l’export : rien n’est écrit</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Stop: the project is neither saved nor opened</source>
        <translation>Arrêter : le projet n’est ni enregistré ni ouvert</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Checking the session&apos;s fingerprint…</source>
        <translation>Vérification de l’empreinte de la session…</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&amp;Open…</source>
        <translation>&amp;Ouvrir…</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Import…</source>
        <translation>&amp;Importer…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open a session after checking how its columns are read (delimiter, time, mapping)</source>
        <translation>Ouvrir une session après avoir vérifié comment ses colonnes sont lues (séparateur, temps, correspondance)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open &amp;Recent</source>
        <translation>Ouvrir un fichier &amp;récent</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Open &amp;Project…</source>
        <translation>Ouvrir un &amp;projet…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reopen a saved project: its session, calibration, options, markers and view</source>
        <translation>Rouvrir un projet enregistré : sa session, son étalonnage, ses options, ses repères et sa vue</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Save Project</source>
        <translation>&amp;Enregistrer le projet</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save the session&apos;s path and checksum, calibration, options, markers and view</source>
        <translation>Enregistrer le chemin et la somme de contrôle de la session, l’étalonnage, les options, les repères et la vue</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save Project &amp;As…</source>
        <translation>Enregistrer le projet &amp;sous…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Load &amp;Calibration…</source>
        <translation>Charger un é&amp;talonnage…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Use a calibration file for the processing</source>
        <translation>Utiliser un fichier d’étalonnage pour le calcul</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Export Data…</source>
        <translation>&amp;Exporter les données…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Write chosen curves as CSV (standard or French Excel) or MATLAB .mat</source>
        <translation>Écrire les courbes choisies en CSV (standard ou Excel français) ou en MATLAB .mat</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export &amp;Plots…</source>
        <translation>Exporter les &amp;graphiques…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save the plots shown as PNG, SVG or PDF</source>
        <translation>Enregistrer les graphiques affichés en PNG, SVG ou PDF</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Zoom &amp;in</source>
        <translation>Zoom a&amp;vant</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Zoom &amp;out</source>
        <translation>Zoom a&amp;rrière</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Reset zoom</source>
        <translation>&amp;Réinitialiser le zoom</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show the whole session, every value axis fitted</source>
        <translation>Afficher toute la session, chaque axe des valeurs ajusté</translation>
    </message>
    <message>
        <location line="+266"/>
        <source>Recorded %1</source>
        <translation>%1 enregistré</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Unsaved changes</source>
        <translation>Modifications non enregistrées</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save the markers, cursors, calibration and options of this session as a project?</source>
        <translation>Enregistrer les repères, curseurs, l’étalonnage et les options de cette session dans un projet ?</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Without saving they are lost.</source>
        <translation>Sans enregistrement, ils sont perdus.</translation>
    </message>
    <message>
        <location line="-284"/>
        <source>Place cursor &amp;A</source>
        <translation>Placer le curseur &amp;A</translation>
    </message>
    <message>
        <location line="-179"/>
        <source>Use order %1</source>
        <translation>Utiliser l’ordre %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The longest filter this session allows: order %1 instead of %2</source>
        <translation>Le filtre le plus long que permet cette session : ordre %1 au lieu de %2</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Use %1 Hz</source>
        <translation>Utiliser %1 Hz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The lowest cut-off whose start-up transients leave some of this session clear</source>
        <translation>La fréquence de coupure la plus basse dont les transitoires de démarrage laissent une partie de la session intacte</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Turn the low-pass off</source>
        <translation>Désactiver le passe-bas</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Turn the pre-filter off</source>
        <translation>Désactiver le préfiltre</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Process the session without this filter</source>
        <translation>Traiter la session sans ce filtre</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Open the file again with its rate and column roles</source>
        <translation>Rouvrir le fichier avec sa fréquence et le rôle de ses colonnes</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Show the Processing panel</source>
        <translation>Afficher le panneau Calcul</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The settings this message is about</source>
        <translation>Les réglages dont parle ce message</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>Protocol</source>
        <translation>Protocole</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Feedback</source>
        <translation>Rétroaction</translation>
    </message>
    <message>
        <location line="+51"/>
        <source>Open a recorded session (NI text, LabVIEW .lvm, CSV, BROAD HDF5)</source>
        <translation>Ouvrir une session enregistrée (texte NI, LabVIEW .lvm, CSV, BROAD HDF5)</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>Put cursor A under the pointer, or in the middle of the view</source>
        <translation>Placer le curseur A sous le pointeur, ou au milieu de la vue</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Place cursor &amp;B</source>
        <translation>Placer le curseur &amp;B</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Put cursor B under the pointer, or in the middle of the view</source>
        <translation>Placer le curseur B sous le pointeur, ou au milieu de la vue</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Select the range between A and B</source>
        <translation>Sélectionner l’intervalle entre A et B</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show the statistics of every curve between the cursors</source>
        <translation>Afficher les statistiques de chaque courbe entre les curseurs</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Clear cursors and range</source>
        <translation>&amp;Effacer les curseurs et l’intervalle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Remove cursors A and B and the selected range</source>
        <translation>Retirer les curseurs A et B et l’intervalle sélectionné</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Add &amp;marker</source>
        <translation>Ajouter un &amp;repère</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Add a named event marker under the pointer, or in the middle of the view</source>
        <translation>Ajouter un repère d’événement nommé sous le pointeur, ou au milieu de la vue</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Next marker</source>
        <translation>Repère &amp;suivant</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Go to the next marker after cursor A</source>
        <translation>Aller au repère suivant après le curseur A</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Previous marker</source>
        <translation>Repère &amp;précédent</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Go to the marker before cursor A</source>
        <translation>Aller au repère avant le curseur A</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Live acquisition</source>
        <translation>Acquisition en &amp;direct</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Read a source live (the simulator, a replay, a DAQ): plots, attitude, counters, recording</source>
        <translation>Lire une source en direct (le simulateur, une relecture, une carte d’acquisition) : graphiques, attitude, compteurs, enregistrement</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Keyboard and mouse</source>
        <translation>&amp;Clavier et souris</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Every gesture of the plots and every shortcut</source>
        <translation>Tous les gestes des graphiques et tous les raccourcis</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;About Geste workbench</source>
        <translation>À &amp;propos de l’atelier Geste</translation>
    </message>
    <message>
        <location line="+64"/>
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&amp;View</source>
        <translation>&amp;Affichage</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Plots</source>
        <translation>&amp;Graphiques</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Session and processing panel</source>
        <translation>Panneau &amp;session et calcul</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Inspector panel</source>
        <translation>Panneau &amp;inspecteur</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>P&amp;rotocol panel</source>
        <translation>Panneau p&amp;rotocole</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Feedback panel</source>
        <translation>Panneau de &amp;rétroaction</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Cursors</source>
        <translation>&amp;Curseurs</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Acquisition</source>
        <translation>&amp;Acquisition</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Help</source>
        <translation>Ai&amp;de</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Session</source>
        <translation>Session</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Reading %1</source>
        <translation>Lecture de %1</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Opening cancelled</source>
        <translation>Ouverture annulée</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Processing failed: %1</source>
        <translation>Le calcul a échoué : %1</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Calibration: %1</source>
        <translation>Étalonnage : %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Exported %1</source>
        <translation>%1 exporté</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Export cancelled</source>
        <translation>Export annulé</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Export failed</source>
        <translation>L’export a échoué</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The file could not be written.</source>
        <translation>Le fichier n’a pas pu être écrit.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Project saved to %1</source>
        <translation>Projet enregistré dans %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Project %1 reopened</source>
        <translation>Projet %1 rouvert</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+6"/>
        <source>Project</source>
        <translation>Projet</translation>
    </message>
    <message>
        <location line="-5"/>
        <source>The project could not be saved or opened.</source>
        <translation>Le projet n’a pas pu être enregistré ou ouvert.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>The session has changed</source>
        <translation>La session a changé</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open &amp;Anyway</source>
        <translation>Ouvrir &amp;quand même</translation>
    </message>
</context>
<context>
    <name>geste::app::MarkerModel</name>
    <message>
        <location filename="../../ui/models/markers.cpp" line="+28"/>
        <location line="+47"/>
        <source>Marker %1</source>
        <translation>Repère %1</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>%1 s — %2</source>
        <translation>%1 s — %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Double-click to rename; Go to centres the plots on it</source>
        <translation>Double-cliquez pour renommer ; Aller à centre les graphiques dessus</translation>
    </message>
</context>
<context>
    <name>geste::app::MedallionView</name>
    <message>
        <location filename="../../ui/views/medallion_view.cpp" line="+65"/>
        <source>The medallion in the computed attitude: x red, y green, z blue; the grey disc is the ground, N north and W west</source>
        <translation>Le médaillon dans l’attitude calculée : x rouge, y vert, z bleu ; le disque gris est le sol, N le nord et W l’ouest</translation>
    </message>
    <message>
        <location line="+57"/>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>W</source>
        <translation>O</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>z</source>
        <translation>z</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>no attitude</source>
        <translation>pas d’attitude</translation>
    </message>
</context>
<context>
    <name>geste::app::OverviewStrip</name>
    <message>
        <location filename="../../ui/views/overview_strip.cpp" line="+29"/>
        <source>The whole session: drag to move the view, wheel to zoom</source>
        <translation>Toute la session : faites glisser pour déplacer la vue, molette pour zoomer</translation>
    </message>
</context>
<context>
    <name>geste::app::PanelSection</name>
    <message>
        <location filename="../../ui/views/processing_panel_section.cpp" line="+22"/>
        <source>Click to fold or unfold this section</source>
        <translation>Cliquez pour replier ou déplier cette section</translation>
    </message>
</context>
<context>
    <name>geste::app::ProcessingController</name>
    <message>
        <location filename="../../ui/controllers/processing_controller.cpp" line="+70"/>
        <source>Open a session to process it.</source>
        <translation>Ouvrez une session pour la calculer.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Choose a calibration to see angles: load a calibration file, compute one from a calibration session, or pick one from the library.</source>
        <translation>Choisissez un étalonnage pour voir les angles : chargez un fichier d’étalonnage, calculez-en un à partir d’une session d’étalonnage, ou prenez-en un dans la bibliothèque.</translation>
    </message>
</context>
<context>
    <name>geste::app::ProcessingPanel</name>
    <message>
        <location filename="../../ui/views/processing_panel.cpp" line="+78"/>
        <source>Automatic (first still period)</source>
        <translation>Automatique (première période immobile)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>From the start until</source>
        <translation>Du début jusqu’à</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+1"/>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Zero phase (forward and backward)</source>
        <translation>Phase nulle (aller et retour)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> kg</source>
        <translation> kg</translation>
    </message>
    <message>
        <location line="+203"/>
        <source>Static (inclinometer)</source>
        <translation>Statique (inclinomètre)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dynamic (one free axis)</source>
        <translation>Dynamique (un axe libre)</translation>
    </message>
    <message>
        <location line="-155"/>
        <source>TRIAD</source>
        <translation>TRIAD</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Wahba (least squares)</source>
        <translation>Wahba (moindres carrés)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How gravity and the field give the attitude (in dynamic mode: of the static interval)</source>
        <translation>Comment la pesanteur et le champ donnent l’attitude (en mode dynamique : celle de l’intervalle immobile)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Sensor %1 axis</source>
        <translation>Axe %1 du capteur</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The one sensor axis the motion turns about</source>
        <translation>Le seul axe du capteur autour duquel tourne le mouvement</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The sensor is still from the start of the session until this time</source>
        <translation>Le capteur est immobile du début de la session jusqu’à cet instant</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Off</source>
        <translation>Désactivé</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Butterworth low-pass of the results: the angles in static mode, the earth-frame acceleration in dynamic mode (velocity and position integrate the unfiltered acceleration)</source>
        <translation>Passe-bas de Butterworth des résultats : les angles en mode statique, l’accélération dans le repère terrestre en mode dynamique (vitesse et position intègrent l’accélération non filtrée)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Butterworth low-pass of the calibrated readings before the attitude is computed</source>
        <translation>Passe-bas de Butterworth des mesures étalonnées avant le calcul de l’attitude</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Butterworth order (both filters)</source>
        <translation>Ordre du Butterworth (les deux filtres)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Forward and backward: no delay, as the report&apos;s figures. Off: forward only, as a live display would show</source>
        <translation>Aller et retour : sans retard, comme les figures du rapport. Désactivé : aller seulement, comme un affichage en direct</translation>
    </message>
    <message>
        <location line="-37"/>
        <location line="+39"/>
        <source>None</source>
        <translation>Aucun</translation>
    </message>
    <message>
        <location line="-67"/>
        <source>Magnetometer heading (9D)</source>
        <translation>Cap par le magnétomètre (9D)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Velocity and position</source>
        <translation>Vitesse et position</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Static: the attitude of every sample, when only gravity acts. Dynamic: the sensor turns about one of its axes only, and the motion&apos;s acceleration, velocity and position are computed. 9-axis fusion (sessions with a gyroscope): free 3-D motion, the gyroscope integrated and corrected by the accelerometer and the magnetometer.</source>
        <translation>Statique : l’attitude de chaque échantillon, quand seule la pesanteur agit. Dynamique : le capteur ne tourne qu’autour d’un de ses axes, et l’accélération, la vitesse et la position du mouvement sont calculées. Fusion 9 axes (sessions avec gyroscope) : mouvement 3D libre, le gyroscope étant intégré puis corrigé par l’accéléromètre et le magnétomètre.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Medallion voltages</source>
        <translation>Tensions du médaillon</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Physical units (IMU)</source>
        <translation>Unités physiques (IMU)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Medallion voltages: ratiometric readings turned into physical ones by a calibration. Physical units: a digital IMU&apos;s readings (m/s², rad/s or deg/s, µT), used as they are (the CLI&apos;s --profile generic)</source>
        <translation>Tensions du médaillon : mesures ratiométriques converties en grandeurs physiques par un étalonnage. Unités physiques : les mesures d’une centrale inertielle numérique (m/s², rad/s ou °/s, µT), utilisées telles quelles (--profile generic de la CLI)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>VQF</source>
        <translation>VQF</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>VQF offline (forward and backward)</source>
        <translation>VQF hors ligne (aller et retour)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Madgwick</source>
        <translation>Madgwick</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mahony</source>
        <translation>Mahony</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The orientation filter, with its published default parameters. VQF offline runs VQF forward and backward over the recording: no lag, recordings only.</source>
        <translation>Le filtre d’orientation, avec ses paramètres par défaut publiés. VQF hors ligne passe VQF à l’aller et au retour sur l’enregistrement : aucun retard, enregistrements uniquement.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>On: the heading follows magnetic north (9D). Off: gyroscope and accelerometer only (6D), roll and pitch absolute, the yaw relative to the start</source>
        <translation>Activé : le cap suit le nord magnétique (9D). Désactivé : gyroscope et accéléromètre seuls (6D), roulis et tangage absolus, lacet relatif au départ</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Bias at rest</source>
        <translation>Biais au repos</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bias, scale, misalignment</source>
        <translation>Biais, échelle, désalignement</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Gyroscope calibration from this recording&apos;s still periods before the filter: none (the rates as read; VQF and Mahony estimate the bias anyway), the bias at rest, or the bias, scale and misalignment from six poses or more</source>
        <translation>Étalonnage du gyroscope à partir des périodes immobiles de cet enregistrement, avant le filtre : aucun (vitesses telles que lues ; VQF et Mahony estiment de toute façon le biais), le biais au repos, ou le biais, l’échelle et le désalignement à partir de six poses ou plus</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>From the file</source>
        <translation>D’après le fichier</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>rad/s</source>
        <translation>rad/s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>deg/s</source>
        <translation>°/s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The gyroscope channels&apos; unit when the file does not say it, or says it wrong</source>
        <translation>L’unité des voies du gyroscope quand le fichier ne l’indique pas ou l’indique mal</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Integrate the earth-frame acceleration into velocity and position, with zero-velocity updates at the still periods: drifts between stops</source>
        <translation>Intégrer l’accélération dans le repère terrestre en vitesse et position, avec remise à zéro de la vitesse aux périodes immobiles : dérive entre les arrêts</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>The athlete&apos;s or the load&apos;s mass: force and power in dynamic mode</source>
        <translation>La masse de l’athlète ou de la charge : force et puissance en mode dynamique</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+73"/>
        <source>Mode</source>
        <translation>Mode</translation>
    </message>
    <message>
        <location line="-72"/>
        <source>Sensor</source>
        <translation>Capteur</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Method</source>
        <translation>Méthode</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Filter</source>
        <translation>Filtre</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Gyro calibration</source>
        <translation>Étalonnage du gyroscope</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Gyro unit</source>
        <translation>Unité du gyroscope</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Free axis</source>
        <translation>Axe libre</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Still at</source>
        <translation>Immobile</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Error (RMSE)</source>
        <translation>Erreur (RMSE)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Value</source>
        <translation>Valeur</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Total</source>
        <translation>Total</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Heading</source>
        <translation>Cap</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Inclination</source>
        <translation>Inclinaison</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Samples scored</source>
        <translation>Échantillons évalués</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Results</source>
        <translation>Résultats</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Readings</source>
        <translation>Mesures</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Order</source>
        <translation>Ordre</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Mass</source>
        <translation>Masse</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Error against the optical truth</source>
        <translation>Erreur par rapport à la référence optique</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Site</source>
        <translation>Lieu</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Filter (Butterworth low-pass)</source>
        <translation>Filtre (passe-bas de Butterworth)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Load</source>
        <translation>Charger</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>9-axis fusion</source>
        <translation>Fusion 9 axes</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>From the file (%1)</source>
        <translation>D’après le fichier (%1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>From the file (none: rad/s)</source>
        <translation>D’après le fichier (à défaut : rad/s)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+1"/>
        <source>n/a (6D)</source>
        <translation>n/d (6D)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Not scored: %1</source>
        <translation>Non évalué : %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Scoring…</source>
        <translation>Évaluation…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 against the trial&apos;s optical orientation, over the samples the benchmark scores (magnetic north, nothing fitted), as geste evaluate computes it%2.</source>
        <translation>%1 par rapport à l’orientation optique de l’essai, sur les échantillons évalués par le banc d’essai (nord magnétique, rien d’ajusté), comme le calcule geste evaluate%2.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>; 6D is judged on inclination</source>
        <translation> ; le 6D est évalué sur l’inclinaison</translation>
    </message>
    <message>
        <location line="+89"/>
        <source>9-axis fusion, %1 %2</source>
        <translation>Fusion 9 axes, %1 %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>9D</source>
        <translation>9D</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>6D</source>
        <translation>6D</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Static, Wahba</source>
        <translation>Statique, Wahba</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Static, TRIAD</source>
        <translation>Statique, TRIAD</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Dynamic about %1</source>
        <translation>Dynamique autour de %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>g %1 m/s², %2°</source>
        <translation>g %1 m/s², %2°</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>low-pass %1 Hz, order %2</source>
        <translation>passe-bas %1 Hz, ordre %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>readings low-pass %1 Hz, order %2</source>
        <translation>mesures en passe-bas %1 Hz, ordre %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>no filter</source>
        <translation>sans filtre</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 kg</source>
        <translation>%1 kg</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Processing failed (%1): see the message above the plots.</source>
        <translation>Le calcul a échoué (%1) : voir le message au-dessus des graphiques.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Processing failed: see the message above the plots.</source>
        <translation>Le calcul a échoué : voir le message au-dessus des graphiques.</translation>
    </message>
</context>
<context>
    <name>geste::app::ProgressStrip</name>
    <message>
        <location filename="../../ui/views/progress_strip.cpp" line="+22"/>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
</context>
<context>
    <name>geste::app::ProjectController</name>
    <message>
        <location filename="../../ui/controllers/project_controller.cpp" line="+17"/>
        <source>Geste projects (*.geste);;All files (*)</source>
        <translation>Projets Geste (*.geste);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <location line="+63"/>
        <source>Open a session before saving a project.</source>
        <translation>Ouvrez une session avant d’enregistrer un projet.</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>The session %1 was not at its saved place; the same file (same SHA-256) was found at %2 and is used.</source>
        <translation>La session %1 n’était pas à l’emplacement enregistré ; le même fichier (même SHA-256) a été trouvé en %2 et il est utilisé.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The session %1 has changed since the project was saved (its SHA-256 differs): the curves would not be the saved ones. Open it anyway only if you know why it changed.</source>
        <translation>La session %1 a changé depuis l’enregistrement du projet (son SHA-256 diffère) : les courbes ne seraient pas celles enregistrées. Ne l’ouvrez quand même que si vous savez pourquoi elle a changé.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>the session %1 is missing (also looked next to the project). Put the file back, or keep it next to the project file, then open the project again.</source>
        <translation>la session %1 est introuvable (cherchée aussi à côté du projet). Remettez le fichier en place, ou placez-le à côté du fichier projet, puis rouvrez le projet.</translation>
    </message>
    <message>
        <location line="+62"/>
        <source>Save project</source>
        <translation>Enregistrer le projet</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Open project</source>
        <translation>Ouvrir un projet</translation>
    </message>
</context>
<context>
    <name>geste::app::ProtocolController</name>
    <message>
        <location filename="../../ui/controllers/protocol_controller.cpp" line="+96"/>
        <source>yes</source>
        <translation>oui</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>no</source>
        <translation>non</translation>
    </message>
    <message>
        <location line="+63"/>
        <source>Open a session first.</source>
        <translation>Ouvrez d’abord une session.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Choose a calibration: the medallion&apos;s channels are voltages.</source>
        <translation>Choisissez un étalonnage : les voies du médaillon sont des tensions.</translation>
    </message>
</context>
<context>
    <name>geste::app::ProtocolPanel</name>
    <message>
        <location filename="../../ui/views/protocol_panel.cpp" line="+54"/>
        <source> kg</source>
        <translation> kg</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+2"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="-1"/>
        <source> m/s³</source>
        <translation> m/s³</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Run</source>
        <translation>&amp;Lancer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop this protocol run; the table shown stays</source>
        <translation>Arrêter cette analyse de protocole ; le tableau affiché reste</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Export &amp;table…</source>
        <translation>Exporter le &amp;tableau…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Re&amp;port…</source>
        <translation>&amp;Rapport…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Weight training (guided bar)</source>
        <translation>Musculation (barre guidée)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Archery</source>
        <translation>Tir à l’arc</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Holds (gymnastics)</source>
        <translation>Maintiens (gymnastique)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cyclic sport</source>
        <translation>Sport cyclique</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>none (no force or power)</source>
        <translation>aucune (ni force ni puissance)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The load moved: bar and plates. Force and power need it.</source>
        <translation>La charge déplacée : barre et disques. Nécessaire pour la force et la puissance.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Earth vertical</source>
        <translation>Verticale terrestre</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sensor x</source>
        <translation>Axe x du capteur</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sensor y</source>
        <translation>Axe y du capteur</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sensor z</source>
        <translation>Axe z du capteur</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The direction of the bar&apos;s guide: the vertical, or the sensor axis that lies along it</source>
        <translation>La direction du guide de la barre : la verticale, ou l’axe du capteur qui lui est parallèle</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A hold counts when it lasts at least this long</source>
        <translation>Un maintien compte s’il dure au moins ce temps</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A draw is smooth when the jerk RMS of its last second stays below this (lower is smoother)</source>
        <translation>Une traction est fluide quand le RMS du jerk de sa dernière seconde reste sous ce seuil (plus bas = plus fluide)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The bow medallion&apos;s own calibration; without one, the processing&apos;s calibration is used for both</source>
        <translation>L’étalonnage propre au médaillon de l’arc ; à défaut, l’étalonnage du calcul sert pour les deux</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>none</source>
        <translation>aucune</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The time of the start signal, in session time: adds the reaction time</source>
        <translation>L’instant du signal de départ, en temps de session : ajoute le temps de réaction</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A second medallion on the bow: aligned on the release shock, it adds the hand − bow differential</source>
        <translation>Un second médaillon sur l’arc : aligné sur le choc de la décoche, il ajoute le différentiel main − arc</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Protocol</source>
        <translation>Protocole</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Load mass</source>
        <translation>Masse de la charge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Guide</source>
        <translation>Guidage</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Minimum hold</source>
        <translation>Tenue minimale</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Smooth draw up to</source>
        <translation>Traction régulière jusqu’à</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bow sensor</source>
        <translation>Capteur de l’arc</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bow calibration</source>
        <translation>Étalonnage de l’arc</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Start signal</source>
        <translation>Signal de départ</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Analyse the opened session with this protocol</source>
        <translation>Analyser la session ouverte avec ce protocole</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Analysing…</source>
        <translation>Analyse…</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Click a row: the plots zoom there and cursors A and B mark it</source>
        <translation>Cliquez sur une ligne : les graphiques zooment dessus et les curseurs A et B la délimitent</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Athlete (printed on the report)</source>
        <translation>Athlète (imprimé sur le rapport)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The report&apos;s language (whatever the workbench&apos;s)</source>
        <translation>La langue du rapport (quelle que soit celle de l’atelier)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Write the table as CSV: every column, as geste protocol -o writes it</source>
        <translation>Écrire le tableau en CSV : toutes les colonnes, comme l’écrit geste protocol -o</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Write the coach&apos;s one-page report: PDF or HTML</source>
        <translation>Écrire le rapport d’une page pour l’entraîneur : PDF ou HTML</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>Report written to %1</source>
        <translation>Rapport écrit dans %1</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>None: choose a session…</source>
        <translation>Aucune : choisissez une session…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The processing&apos;s: choose a file…</source>
        <translation>Celui du calcul : choisissez un fichier…</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>Choose the protocol and Run: one row per rep, shot, hold or cycle.</source>
        <translation>Choisissez le protocole et lancez l’analyse : une ligne par répétition, tir, tenue ou cycle.</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>The bow&apos;s session</source>
        <translation>La session de l’arc</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sessions (*.txt *.lvm *.csv);;All files (*)</source>
        <translation>Sessions (*.txt *.lvm *.csv);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The bow medallion&apos;s calibration</source>
        <translation>L’étalonnage du médaillon de l’arc</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Calibrations (*.json);;All files (*)</source>
        <translation>Étalonnages (*.json);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Export the table</source>
        <translation>Exporter le tableau</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Table written to %1</source>
        <translation>Tableau écrit dans %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The coach&apos;s report</source>
        <translation>Le rapport pour l’entraîneur</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PDF (*.pdf);;HTML (*.html)</source>
        <translation>PDF (*.pdf);;HTML (*.html)</translation>
    </message>
</context>
<context>
    <name>geste::app::ResultChartView</name>
    <message>
        <location filename="../../ui/views/result_plots_chart.cpp" line="+46"/>
        <source>still</source>
        <translation>immobile</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>moving</source>
        <translation>en mouvement</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>field disturbed</source>
        <translation>champ perturbé</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>off the free axis</source>
        <translation>hors de l’axe libre</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>no attitude</source>
        <translation>pas d’attitude</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>Eq. 9 uncertainty</source>
        <translation>Incertitude (éq. 9)</translation>
    </message>
</context>
<context>
    <name>geste::app::ResultPlots</name>
    <message>
        <location filename="../../ui/views/result_plots.cpp" line="+24"/>
        <source>&amp;Uncertainty bands (Eq. 9)</source>
        <translation>Bandes d’&amp;incertitude (éq. 9)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Shade the Eq. 9 bound of the calibrated acceleration and field around each axis</source>
        <translation>Ombrer la borne de l’éq. 9 de l’accélération et du champ étalonnés autour de chaque axe</translation>
    </message>
</context>
<context>
    <name>geste::app::SiteEditor</name>
    <message>
        <location filename="../../ui/views/processing_panel_site.cpp" line="+48"/>
        <source>g %1 m/s² · inclination %2°</source>
        <translation>g %1 m/s² · inclinaison %2°</translation>
    </message>
    <message>
        <location line="+4"/>
        <source> · declination %1°</source>
        <translation> · déclinaison %1°</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Place and date</source>
        <translation>Lieu et date</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>g and inclination</source>
        <translation>g et inclinaison</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> m/s²</source>
        <translation> m/s²</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Latitude, positive north</source>
        <translation>Latitude, positive au nord</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Longitude, positive east</source>
        <translation>Longitude, positive à l’est</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Height above the WGS 84 ellipsoid</source>
        <translation>Hauteur au-dessus de l’ellipsoïde WGS 84</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Date of the session: the magnetic field changes over the years (WMM2025 covers 2025 to 2030)</source>
        <translation>Date de la session : le champ magnétique change au fil des ans (WMM2025 couvre 2025 à 2030)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Gravity at the site (the report&apos;s 9.81 m/s² by default)</source>
        <translation>Pesanteur sur le site (9,81 m/s² du rapport par défaut)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Magnetic inclination: the field&apos;s dip below the horizontal (64° in Paris)</source>
        <translation>Inclinaison magnétique : l’angle du champ sous l’horizontale (64° à Paris)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Magnetic north</source>
        <translation>Nord magnétique</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>True north</source>
        <translation>Nord géographique</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>What yaw 0° points to; true north needs a place (its declination)</source>
        <translation>Ce que désigne le lacet 0° ; le nord géographique demande un lieu (sa déclinaison)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Latitude</source>
        <translation>Latitude</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Longitude</source>
        <translation>Longitude</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Height</source>
        <translation>Hauteur</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Date</source>
        <translation>Date</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Gravity</source>
        <translation>Pesanteur</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Inclination</source>
        <translation>Inclinaison</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Yaw from</source>
        <translation>Lacet depuis</translation>
    </message>
</context>
<context>
    <name>geste::app::StartPage</name>
    <message>
        <location filename="../../ui/views/start_page.cpp" line="+24"/>
        <source>Archery draw</source>
        <translation>Tir à l’arc</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The coach&apos;s sample: raise, draw, anchor and release on the drawing wrist</source>
        <translation>L’exemple de l’entraîneur : lever, armer, ancrer et lâcher, au poignet de la main d’armement</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Static poses</source>
        <translation>Poses statiques</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eight held attitudes: the inclinometer mode of the report</source>
        <translation>Huit attitudes tenues : le mode inclinomètre du rapport</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Guided lift</source>
        <translation>Barre guidée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Five reps of a 40 kg guided bar: velocity, force and power</source>
        <translation>Cinq répétitions à la barre guidée de 40 kg : vitesse, force et puissance</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pushes on a table</source>
        <translation>Poussées sur une table</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The dynamic mode: free about z, pushed and stopped — earth-frame acceleration, velocity and position</source>
        <translation>Le mode dynamique : libre autour de z, poussé puis arrêté — accélération, vitesse et position dans le repère terrestre</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Metal nearby</source>
        <translation>Métal à proximité</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Holds with the field disturbed up to 2×: what the disturbance shading and the refused calibration look like</source>
        <translation>Maintiens avec le champ perturbé jusqu’à 2× : l’aspect des zones perturbées et d’un étalonnage refusé</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Calibration tumble</source>
        <translation>Rotation d’étalonnage</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A 75 s hand tumble to compute a calibration from</source>
        <translation>Une rotation à la main de 75 s pour calculer un étalonnage</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Open a session…</source>
        <translation>Ouvrir une session…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Geste workbench</source>
        <translation>Atelier Geste</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Open a recorded session (NI text .txt, LabVIEW .lvm, CSV or a BROAD .hdf5 trial) with File &gt; Open (Ctrl+O), or drop the file anywhere on this window.</source>
        <translation>Ouvrez une session enregistrée (texte NI .txt, LabVIEW .lvm, CSV ou essai BROAD .hdf5) avec Fichier &gt; Ouvrir (Ctrl+O), ou déposez le fichier n’importe où sur cette fenêtre.</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Or try a bundled sample session (simulated, with its calibration):</source>
        <translation>Ou essayez une session d’exemple fournie (simulée, avec son étalonnage) :</translation>
    </message>
</context>
<context>
    <name>geste::app::ToneOutput</name>
    <message>
        <location filename="../../ui/controllers/tone_output.cpp" line="+44"/>
        <source>No audio output on this computer: tones cannot be heard here (the decisions are still listed and marked).</source>
        <translation>Aucune sortie audio sur cet ordinateur : les sons ne peuvent pas être entendus ici (les décisions restent listées et marquées).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Audio output: %1</source>
        <translation>Sortie audio : %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> · sink buffer %1 ms</source>
        <translation> · tampon de sortie %1 ms</translation>
    </message>
</context>
<context>
    <name>geste::app::WorkPanel</name>
    <message>
        <location filename="../../ui/views/work_panel.cpp" line="+26"/>
        <source>%1
%2</source>
        <translation>%1
%2</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>No session: open one (File &gt; Open).</source>
        <translation>Aucune session : ouvrez-en une (Fichier &gt; Ouvrir).</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Session</source>
        <translation>Session</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Calibration</source>
        <translation>Étalonnage</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Processing</source>
        <translation>Calcul</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>None</source>
        <translation>Aucun</translation>
    </message>
</context>
<context>
    <name>geste::app::WorkbenchWords</name>
    <message>
        <location filename="../../ui/models/option_words.cpp" line="+7"/>
        <source>the sample rate (File &gt; Import…)</source>
        <translation>la fréquence d’échantillonnage (Fichier &gt; Importer…)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the column roles (File &gt; Import…)</source>
        <translation>les rôles des colonnes (Fichier &gt; Importer…)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the site fields of the Processing panel</source>
        <translation>les champs du lieu, dans le panneau Calcul</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the gravity field of the Processing panel</source>
        <translation>le champ de la pesanteur, dans le panneau Calcul</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the inclination field of the Processing panel</source>
        <translation>le champ de l’inclinaison, dans le panneau Calcul</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the calibration of the Processing panel</source>
        <translation>l’étalonnage du panneau Calcul</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the results&apos; low-pass cut-off of the Processing panel</source>
        <translation>la coupure du passe-bas des résultats, dans le panneau Calcul</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the readings&apos; low-pass cut-off of the Processing panel</source>
        <translation>la coupure du passe-bas des mesures, dans le panneau Calcul</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the end of the still interval (“From the start until”, Processing panel)</source>
        <translation>la fin de l’intervalle immobile (« Du début jusqu’à », panneau Calcul)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the sensors to calibrate (Calibration, Compute…)</source>
        <translation>les capteurs à étalonner (Étalonnage, Calculer…)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the gyroscope&apos;s unit (File &gt; Import…)</source>
        <translation>l’unité du gyroscope (Fichier &gt; Importer…)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the earth-frame acceleration columns (File &gt; Export)</source>
        <translation>les colonnes d’accélération dans le repère terrestre (Fichier &gt; Exporter)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the gyroscope bias columns (File &gt; Export)</source>
        <translation>les colonnes de biais du gyroscope (Fichier &gt; Exporter)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the lifted mass</source>
        <translation>la masse soulevée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>“Skip damaged rows” (File &gt; Open)</source>
        <translation>« Ignorer les lignes endommagées » (Fichier &gt; Ouvrir)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>the sample rate of %1 (File &gt; Import…)</source>
        <translation>la fréquence d’échantillonnage de %1 (Fichier &gt; Importer…)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the still interval ending at %1</source>
        <translation>l’intervalle immobile finissant à %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>both sensors</source>
        <translation>les deux capteurs</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 sensors</source>
        <translation>les capteurs %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
</context>
</TS>
