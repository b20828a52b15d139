<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="pt_BR">
<context>
    <name>main</name>
    <message>
        <source>RIMU Workbench</source>
        <translation>RIMU Workbench</translation>
    </message>
    <message>
        <source>Open on the simulated lab.</source>
        <translation>Abrir no laboratório simulado.</translation>
    </message>
    <message>
        <source>Never start the simulated lab.</source>
        <translation>Nunca iniciar o laboratório simulado.</translation>
    </message>
    <message>
        <source>Run a short profile on the simulated lab and save the window to FILE.</source>
        <translation>Executar um perfil curto no laboratório simulado e salvar a janela em FILE.</translation>
    </message>
    <message>
        <source>Seconds into the run for --screenshot.</source>
        <translation>Segundos de execução antes da captura de --screenshot.</translation>
    </message>
    <message>
        <source>Feed the live views synthetic samples for S seconds and print the CPU used.</source>
        <translation>Alimentar as visualizações ao vivo com amostras sintéticas por S segundos e imprimir a CPU usada.</translation>
    </message>
    <message>
        <source>Sample rate of --measure-live, Hz.</source>
        <translation>Taxa de amostragem de --measure-live, Hz.</translation>
    </message>
    <message>
        <source>With --screenshot: no profile run, the simulated RIMU streaming only.</source>
        <translation>Com --screenshot: sem execução de perfil, apenas a RIMU simulada transmitindo.</translation>
    </message>
</context>
<context>
    <name>rimu::gui::AlignmentResultPage</name>
    <message>
        <source>Alignment: misalignment fits</source>
        <translation>Alinhamento: ajustes do desalinhamento</translation>
    </message>
    <message>
        <source>Mean error of the five estimators at each rest against the jig angle, with the 4th-order fit and its 95 % prediction band (MATLAB predint).</source>
        <translation>Erro médio dos cinco estimadores em cada repouso em função do ângulo da bancada, com o ajuste de 4ª ordem e sua banda de predição de 95 % (predint do MATLAB).</translation>
    </message>
    <message>
        <source>yaw error</source>
        <translation>erro de guinada</translation>
    </message>
    <message>
        <source>roll error</source>
        <translation>erro de rolagem</translation>
    </message>
    <message>
        <source>pitch error</source>
        <translation>erro de arfagem</translation>
    </message>
    <message>
        <source>jig yaw, °</source>
        <translation>guinada da bancada, °</translation>
    </message>
    <message>
        <source>jig pitch, °</source>
        <translation>arfagem da bancada, °</translation>
    </message>
    <message>
        <source>%1, °</source>
        <translation>%1, °</translation>
    </message>
    <message>
        <source>Yaw run</source>
        <translation>Execução de guinada</translation>
    </message>
    <message>
        <source>Pitch run</source>
        <translation>Execução de arfagem</translation>
    </message>
    <message>
        <source>polynomial</source>
        <translation>polinômio</translation>
    </message>
    <message>
        <source>p1 (x⁴)</source>
        <translation>p1 (x⁴)</translation>
    </message>
    <message>
        <source>p2 (x³)</source>
        <translation>p2 (x³)</translation>
    </message>
    <message>
        <source>p3 (x²)</source>
        <translation>p3 (x²)</translation>
    </message>
    <message>
        <source>p4 (x)</source>
        <translation>p4 (x)</translation>
    </message>
    <message>
        <source>p5</source>
        <translation>p5</translation>
    </message>
    <message>
        <source>RMSE, °</source>
        <translation>RMSE, °</translation>
    </message>
    <message>
        <source>R²</source>
        <translation>R²</translation>
    </message>
    <message>
        <source>max band, °</source>
        <translation>banda máx., °</translation>
    </message>
    <message>
        <source>points</source>
        <translation>pontos</translation>
    </message>
    <message>
        <source>Coefficients (rad, ± 95 %)</source>
        <translation>Coeficientes (rad, ± 95 %)</translation>
    </message>
    <message>
        <source>Device id:</source>
        <translation>Identificação do dispositivo:</translation>
    </message>
    <message>
        <source>Running the five estimators on the two runs…</source>
        <translation>Executando os cinco estimadores nas duas execuções…</translation>
    </message>
    <message>
        <source>Fitted %1 rest points of %2 and %3 of %4.</source>
        <translation>Ajustados %1 pontos de repouso de %2 e %3 de %4.</translation>
    </message>
    <message>
        <source>%1 run (%2 profile), lags in samples: %3.</source>
        <translation>Execução %1 (perfil %2), atrasos em amostras: %3.</translation>
    </message>
    <message>
        <source>Yaw</source>
        <translation>Guinada</translation>
    </message>
    <message>
        <source>Pitch</source>
        <translation>Arfagem</translation>
    </message>
    <message>
        <source>%1: not a jig run (no jig command list)</source>
        <translation>%1: não é uma execução da bancada (sem lista de comandos da bancada)</translation>
    </message>
    <message>
        <source>no alignment polynomials applied before the fit</source>
        <translation>nenhum polinômio de alinhamento aplicado antes do ajuste</translation>
    </message>
    <message>
        <source>Yaw run %1…</source>
        <translation>Execução de guinada %1…</translation>
    </message>
    <message>
        <source>Pitch run %1…</source>
        <translation>Execução de arfagem %1…</translation>
    </message>
</context>
<context>
    <name>rimu::gui::AlignmentWizard</name>
    <message>
        <source>Alignment</source>
        <translation>Alinhamento</translation>
    </message>
    <message>
        <source>Alignment: the two step runs</source>
        <translation>Alinhamento: as duas execuções em degraus</translation>
    </message>
    <message>
        <source>A run of 10° steps of the base (yaw) and one of the top (pitch), each resting 5 s after every step, as yaw_comp_data and pitch_comp_data.</source>
        <translation>Uma execução de degraus de 10° da base (guinada) e uma do topo (arfagem), cada uma com repouso de 5 s após cada degrau, como yaw_comp_data e pitch_comp_data.</translation>
    </message>
    <message>
        <source>Yaw run</source>
        <translation>Execução de guinada</translation>
    </message>
    <message>
        <source>Pitch run</source>
        <translation>Execução de arfagem</translation>
    </message>
    <message>
        <source>Yaw run evaluation:</source>
        <translation>Avaliação da execução de guinada:</translation>
    </message>
    <message>
        <source>default (quirks fixed)</source>
        <translation>padrão (peculiaridades corrigidas)</translation>
    </message>
    <message>
        <source>dissertation</source>
        <translation>dissertação</translation>
    </message>
    <message>
        <source>Pitch run profile:</source>
        <translation>Perfil da execução de arfagem:</translation>
    </message>
</context>
<context>
    <name>rimu::gui::AttitudePanel</name>
    <message>
        <source>Filter whose estimate the board shows</source>
        <translation>Filtro cuja estimativa a placa mostra</translation>
    </message>
    <message>
        <source>Reference ghost</source>
        <translation>Fantasma da referência</translation>
    </message>
    <message>
        <source>Reset view</source>
        <translation>Redefinir vista</translation>
    </message>
    <message>
        <source>Filter:</source>
        <translation>Filtro:</translation>
    </message>
    <message>
        <source>yaw %1°  roll %2°  pitch %3°</source>
        <translation>guinada %1°  rolagem %2°  arfagem %3°</translation>
    </message>
</context>
<context>
    <name>rimu::gui::ComputePage</name>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>Retry</source>
        <translation>Tentar novamente</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Cancelado.</translation>
    </message>
    <message>
        <source>Live run: command %1 of %2</source>
        <translation>Execução ao vivo: comando %1 de %2</translation>
    </message>
    <message>
        <source>Live run into %1: %2</source>
        <translation>Execução ao vivo em %1: %2</translation>
    </message>
    <message>
        <source>Stopping…</source>
        <translation>Parando…</translation>
    </message>
    <message>
        <source>Starting the live run of &apos;%1&apos;…</source>
        <translation>Iniciando a execução ao vivo de &apos;%1&apos;…</translation>
    </message>
    <message>
        <source>Failed.</source>
        <translation>Falhou.</translation>
    </message>
</context>
<context>
    <name>rimu::gui::DevicesPanel</name>
    <message>
        <source>0xA0  LSM6DS33, 500 Hz</source>
        <translation>0xA0  LSM6DS33, 500 Hz</translation>
    </message>
    <message>
        <source>0xA1  LIS3MDL, 500 Hz</source>
        <translation>0xA1  LIS3MDL, 500 Hz</translation>
    </message>
    <message>
        <source>0xA2  LSM6DS33 + LIS3MDL, 500 Hz</source>
        <translation>0xA2  LSM6DS33 + LIS3MDL, 500 Hz</translation>
    </message>
    <message>
        <source>0xA3  BNO055 raw, 100 Hz</source>
        <translation>0xA3  BNO055 bruto, 100 Hz</translation>
    </message>
    <message>
        <source>0xA4  all raw, 100 Hz</source>
        <translation>0xA4  todos brutos, 100 Hz</translation>
    </message>
    <message>
        <source>0xA5  all raw + BNO055 quaternion, 100 Hz</source>
        <translation>0xA5  todos brutos + quatérnio do BNO055, 100 Hz</translation>
    </message>
    <message>
        <source>0xA6  LSM6DS33 500 Hz + all at 100 Hz</source>
        <translation>0xA6  LSM6DS33 a 500 Hz + todos a 100 Hz</translation>
    </message>
    <message>
        <source>0xA7  LSM6DS33 + LIS3MDL, 750 Hz</source>
        <translation>0xA7  LSM6DS33 + LIS3MDL, 750 Hz</translation>
    </message>
    <message>
        <source>0xAA  with temperature, 100 Hz</source>
        <translation>0xAA  com temperatura, 100 Hz</translation>
    </message>
    <message>
        <source>Ports</source>
        <translation>Portas</translation>
    </message>
    <message>
        <source>A tty path, bt:NAME or bt:ADDRESS</source>
        <translation>Um caminho tty, bt:NOME ou bt:ENDEREÇO</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Atualizar</translation>
    </message>
    <message>
        <source>Search Bluetooth</source>
        <translation>Procurar Bluetooth</translation>
    </message>
    <message>
        <source>RIMU:</source>
        <translation>RIMU:</translation>
    </message>
    <message>
        <source>Jig:</source>
        <translation>Bancada:</translation>
    </message>
    <message>
        <source>Bluetooth:</source>
        <translation>Bluetooth:</translation>
    </message>
    <message>
        <source>Connections</source>
        <translation>Conexões</translation>
    </message>
    <message>
        <source>Connect RIMU</source>
        <translation>Conectar RIMU</translation>
    </message>
    <message>
        <source>Connect jig</source>
        <translation>Conectar bancada</translation>
    </message>
    <message>
        <source>RIMU acquisition</source>
        <translation>Aquisição da RIMU</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Start stream</source>
        <translation>Iniciar fluxo</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Parar</translation>
    </message>
    <message>
        <source>BNO055 status</source>
        <translation>Estado do BNO055</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>desconhecido</translation>
    </message>
    <message>
        <source>Action:</source>
        <translation>Ação:</translation>
    </message>
    <message>
        <source>Duration:</source>
        <translation>Duração:</translation>
    </message>
    <message>
        <source>RIMU link statistics</source>
        <translation>Estatísticas do enlace da RIMU</translation>
    </message>
    <message>
        <source>Data rate:</source>
        <translation>Taxa de dados:</translation>
    </message>
    <message>
        <source>Sample rate:</source>
        <translation>Taxa de amostragem:</translation>
    </message>
    <message>
        <source>Frames:</source>
        <translation>Quadros:</translation>
    </message>
    <message>
        <source>Errors:</source>
        <translation>Erros:</translation>
    </message>
    <message>
        <source>Resyncs:</source>
        <translation>Ressincronizações:</translation>
    </message>
    <message>
        <source>Gaps:</source>
        <translation>Lacunas:</translation>
    </message>
    <message>
        <source>Skipped bytes:</source>
        <translation>Bytes descartados:</translation>
    </message>
    <message>
        <source>Connection losses:</source>
        <translation>Perdas de conexão:</translation>
    </message>
    <message>
        <source>no adapter</source>
        <translation>sem adaptador</translation>
    </message>
    <message>
        <source>ready</source>
        <translation>pronto</translation>
    </message>
    <message>
        <source>Simulated RIMU (%1)</source>
        <translation>RIMU simulada (%1)</translation>
    </message>
    <message>
        <source>Simulated jig (%1)</source>
        <translation>Bancada simulada (%1)</translation>
    </message>
    <message>
        <source>Bluetooth %1 (%2)</source>
        <translation>Bluetooth %1 (%2)</translation>
    </message>
    <message numerus="yes">
        <source>%n device(s) found</source>
        <translation>
            <numerusform>%n dispositivo encontrado</numerusform>
            <numerusform>%n dispositivos encontrados</numerusform>
        </translation>
    </message>
    <message>
        <source>search failed: %1</source>
        <translation>a busca falhou: %1</translation>
    </message>
    <message>
        <source>searching…</source>
        <translation>procurando…</translation>
    </message>
    <message>
        <source>Disconnect RIMU</source>
        <translation>Desconectar RIMU</translation>
    </message>
    <message>
        <source>Disconnect jig</source>
        <translation>Desconectar bancada</translation>
    </message>
    <message>
        <source>RIMU: %1 for %2 s</source>
        <translation>RIMU: %1 por %2 s</translation>
    </message>
    <message>
        <source>asking…</source>
        <translation>consultando…</translation>
    </message>
    <message>
        <source>system %1/3, gyro %2/3, acc %3/3, mag %4/3; self-test 0x%5</source>
        <translation>sistema %1/3, giro %2/3, acel %3/3, mag %4/3; autoteste 0x%5</translation>
    </message>
    <message>
        <source>%1 kB/s</source>
        <translation>%1 kB/s</translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
</context>
<context>
    <name>rimu::gui::EvalOptionsWidget</name>
    <message>
        <source>default (quirks fixed)</source>
        <translation>padrão (peculiaridades corrigidas)</translation>
    </message>
    <message>
        <source>dissertation (2018 pipeline exactly)</source>
        <translation>dissertação (processamento de 2018 exatamente)</translation>
    </message>
    <message>
        <source>Evaluation profile:</source>
        <translation>Perfil de avaliação:</translation>
    </message>
    <message>
        <source>Sensor scenario:</source>
        <translation>Cenário de sensores:</translation>
    </message>
    <message>
        <source>looked for next to the recording</source>
        <translation>procurada ao lado da gravação</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Procurar…</translation>
    </message>
    <message>
        <source>LIS3MDL calibration:</source>
        <translation>Calibração do LIS3MDL:</translation>
    </message>
    <message>
        <source>LIS3MDL calibration</source>
        <translation>Calibração do LIS3MDL</translation>
    </message>
    <message>
        <source>Calibrations (*.json *.mat *.csv);;All files (*)</source>
        <translation>Calibrações (*.json *.mat *.csv);;Todos os arquivos (*)</translation>
    </message>
</context>
<context>
    <name>rimu::gui::GyroCalibrationWizard</name>
    <message>
        <source>Gyro calibration</source>
        <translation>Calibração do giroscópio</translation>
    </message>
    <message>
        <source>Gyro calibration: data</source>
        <translation>Calibração do giroscópio: dados</translation>
    </message>
    <message>
        <source>A jig run in which one motor turns at a sequence of constant speeds (giro_test_filt2), recorded or run now.</source>
        <translation>Uma execução da bancada em que um motor gira numa sequência de velocidades constantes (giro_test_filt2), gravada ou executada agora.</translation>
    </message>
    <message>
        <source>Speed-step run</source>
        <translation>Execução em degraus de velocidade</translation>
    </message>
    <message>
        <source>automatic (LSM6DS33 first)</source>
        <translation>automático (LSM6DS33 primeiro)</translation>
    </message>
    <message>
        <source>Gyroscope:</source>
        <translation>Giroscópio:</translation>
    </message>
</context>
<context>
    <name>rimu::gui::GyroResultPage</name>
    <message>
        <source>Gyro calibration: bias and gain</source>
        <translation>Calibração do giroscópio: viés e ganho</translation>
    </message>
    <message>
        <source>Mean readings of the constant-speed and rest windows against the commanded speed; the gain is 1/|slope| of the driven axis, the bias the mean at rest.</source>
        <translation>Leituras médias das janelas de velocidade constante e de repouso em função da velocidade comandada; o ganho é 1/|inclinação| do eixo acionado, o viés é a média em repouso.</translation>
    </message>
    <message>
        <source>Bias (x, y, z), °/s:</source>
        <translation>Viés (x, y, z), °/s:</translation>
    </message>
    <message>
        <source>Gain of the driven axis:</source>
        <translation>Ganho do eixo acionado:</translation>
    </message>
    <message>
        <source>Driven:</source>
        <translation>Acionado:</translation>
    </message>
    <message>
        <source>Timing:</source>
        <translation>Temporização:</translation>
    </message>
    <message>
        <source>Jig acceleration:</source>
        <translation>Aceleração da bancada:</translation>
    </message>
    <message>
        <source>commanded speed of the driven motor, °/s</source>
        <translation>velocidade comandada do motor acionado, °/s</translation>
    </message>
    <message>
        <source>mean reading, °/s</source>
        <translation>leitura média, °/s</translation>
    </message>
    <message>
        <source>axis</source>
        <translation>eixo</translation>
    </message>
    <message>
        <source>slope</source>
        <translation>inclinação</translation>
    </message>
    <message>
        <source>± 95 %</source>
        <translation>± 95 %</translation>
    </message>
    <message>
        <source>offset, °/s</source>
        <translation>deslocamento, °/s</translation>
    </message>
    <message>
        <source>residual σ, °/s</source>
        <translation>σ residual, °/s</translation>
    </message>
    <message>
        <source>R²</source>
        <translation>R²</translation>
    </message>
    <message>
        <source>gain</source>
        <translation>ganho</translation>
    </message>
    <message>
        <source>bias, °/s</source>
        <translation>viés, °/s</translation>
    </message>
    <message>
        <source>Fit per axis</source>
        <translation>Ajuste por eixo</translation>
    </message>
    <message>
        <source>command</source>
        <translation>comando</translation>
    </message>
    <message>
        <source>commanded, °/s</source>
        <translation>comandada, °/s</translation>
    </message>
    <message>
        <source>start, s</source>
        <translation>início, s</translation>
    </message>
    <message>
        <source>end, s</source>
        <translation>fim, s</translation>
    </message>
    <message>
        <source>samples</source>
        <translation>amostras</translation>
    </message>
    <message>
        <source>mean x</source>
        <translation>média x</translation>
    </message>
    <message>
        <source>mean y</source>
        <translation>média y</translation>
    </message>
    <message>
        <source>mean z</source>
        <translation>média z</translation>
    </message>
    <message>
        <source>Windows</source>
        <translation>Janelas</translation>
    </message>
    <message>
        <source>Device id:</source>
        <translation>Identificação do dispositivo:</translation>
    </message>
    <message>
        <source>Fitting the speed steps of %1…</source>
        <translation>Ajustando os degraus de velocidade de %1…</translation>
    </message>
    <message>
        <source>Reading %1…</source>
        <translation>Lendo %1…</translation>
    </message>
    <message>
        <source>Fitting…</source>
        <translation>Ajustando…</translation>
    </message>
    <message>
        <source>Fitted %1 windows of %2 from %3.</source>
        <translation>Ajustadas %1 janelas de %2 a partir de %3.</translation>
    </message>
    <message>
        <source>%1 %2 %3 (± %4 %5 %6, %7)</source>
        <translation>%1 %2 %3 (± %4 %5 %6, %7)</translation>
    </message>
    <message>
        <source>from %1 rest samples</source>
        <translation>a partir de %1 amostras em repouso</translation>
    </message>
    <message>
        <source>from the fit&apos;s offset: the run has no rest</source>
        <translation>a partir do deslocamento do ajuste: a execução não tem repouso</translation>
    </message>
    <message>
        <source>%1 ± %2 (%3 axis; the other axes are not excited: gain 1)</source>
        <translation>%1 ± %2 (eixo %3; os outros eixos não são excitados: ganho 1)</translation>
    </message>
    <message>
        <source>the %1 motor, seen by the %2 axis (sign %3, %4)</source>
        <translation>o motor da %1, visto pelo eixo %2 (sinal %3, %4)</translation>
    </message>
    <message>
        <source>base</source>
        <translation>base</translation>
    </message>
    <message>
        <source>top</source>
        <translation>topo</translation>
    </message>
    <message>
        <source>detected</source>
        <translation>detectado</translation>
    </message>
    <message>
        <source>as given</source>
        <translation>como informado</translation>
    </message>
    <message>
        <source>t_recording = %1·t_jig %2 %3 s (correlation %4)</source>
        <translation>t_gravação = %1·t_bancada %2 %3 s (correlação %4)</translation>
    </message>
    <message>
        <source>%1 ± %2 °/s² over %3 ramps (as read: %4 ± %5)</source>
        <translation>%1 ± %2 °/s² em %3 rampas (como lido: %4 ± %5)</translation>
    </message>
    <message>
        <source>no ramp long enough</source>
        <translation>nenhuma rampa longa o suficiente</translation>
    </message>
    <message>
        <source>1 (not excited)</source>
        <translation>1 (não excitado)</translation>
    </message>
    <message>
        <source>rest</source>
        <translation>repouso</translation>
    </message>
    <message>
        <source>cmd %1</source>
        <translation>cmd %1</translation>
    </message>
    <message>
        <source>%1 axis</source>
        <translation>eixo %1</translation>
    </message>
    <message>
        <source>%1: no gyroscope stream (lsm6ds33, imu or bno055)</source>
        <translation>%1: nenhum fluxo de giroscópio (lsm6ds33, imu ou bno055)</translation>
    </message>
    <message>
        <source>%1: no %2 gyroscope stream</source>
        <translation>%1: nenhum fluxo de giroscópio %2</translation>
    </message>
</context>
<context>
    <name>rimu::gui::LiveAcquisition</name>
    <message>
        <source>the profile cannot run: %1</source>
        <translation>o perfil não pode ser executado: %1</translation>
    </message>
    <message>
        <source>the simulated lab cannot start: %1</source>
        <translation>o laboratório simulado não pode iniciar: %1</translation>
    </message>
    <message>
        <source>recorded %1 samples and %2 jig replies into %3</source>
        <translation>gravadas %1 amostras e %2 respostas da bancada em %3</translation>
    </message>
    <message>
        <source>the run was aborted</source>
        <translation>a execução foi abortada</translation>
    </message>
    <message>
        <source>the run failed</source>
        <translation>a execução falhou</translation>
    </message>
</context>
<context>
    <name>rimu::gui::LivePanel</name>
    <message>
        <source>Pause</source>
        <translation>Pausar</translation>
    </message>
    <message>
        <source>Pause or resume the live plots (F8)</source>
        <translation>Pausar ou retomar os gráficos ao vivo (F8)</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Limpar</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Visible time span</source>
        <translation>Intervalo de tempo visível</translation>
    </message>
    <message>
        <source>Span:</source>
        <translation>Intervalo:</translation>
    </message>
    <message>
        <source>Gyroscopes</source>
        <translation>Giroscópios</translation>
    </message>
    <message>
        <source>Accelerometers</source>
        <translation>Acelerômetros</translation>
    </message>
    <message>
        <source>Magnetometers</source>
        <translation>Magnetômetros</translation>
    </message>
    <message>
        <source>Temperature</source>
        <translation>Temperatura</translation>
    </message>
    <message>
        <source>Euler angles</source>
        <translation>Ângulos de Euler</translation>
    </message>
    <message>
        <source>Errors</source>
        <translation>Erros</translation>
    </message>
    <message>
        <source>LSM6DS33 gyro %1</source>
        <translation>LSM6DS33 giro %1</translation>
    </message>
    <message>
        <source>°/s</source>
        <translation>°/s</translation>
    </message>
    <message>
        <source>LSM6DS33 acc %1</source>
        <translation>LSM6DS33 acel %1</translation>
    </message>
    <message>
        <source>g</source>
        <translation>g</translation>
    </message>
    <message>
        <source>LIS3MDL mag %1</source>
        <translation>LIS3MDL mag %1</translation>
    </message>
    <message>
        <source>raw·40/32768</source>
        <translation>bruto·40/32768</translation>
    </message>
    <message>
        <source>BNO055 gyro %1</source>
        <translation>BNO055 giro %1</translation>
    </message>
    <message>
        <source>BNO055 acc %1</source>
        <translation>BNO055 acel %1</translation>
    </message>
    <message>
        <source>BNO055 mag %1</source>
        <translation>BNO055 mag %1</translation>
    </message>
    <message>
        <source>raw/409.6</source>
        <translation>bruto/409,6</translation>
    </message>
    <message>
        <source>LSM6DS33 temperature</source>
        <translation>Temperatura do LSM6DS33</translation>
    </message>
    <message>
        <source>°C</source>
        <translation>°C</translation>
    </message>
    <message>
        <source>Channels shown in the plot</source>
        <translation>Canais mostrados no gráfico</translation>
    </message>
    <message>
        <source>cursor at %1 s</source>
        <translation>cursor em %1 s</translation>
    </message>
    <message>
        <source>yaw</source>
        <translation>guinada</translation>
    </message>
    <message>
        <source>roll</source>
        <translation>rolagem</translation>
    </message>
    <message>
        <source>pitch</source>
        <translation>arfagem</translation>
    </message>
    <message>
        <source>jig reference %1</source>
        <translation>referência da bancada %1</translation>
    </message>
    <message>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <source>%1 error %2</source>
        <translation>%1 erro %2</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Retomar</translation>
    </message>
</context>
<context>
    <name>rimu::gui::MagCalibrationWizard</name>
    <message>
        <source>Magnetometer calibration</source>
        <translation>Calibração do magnetômetro</translation>
    </message>
</context>
<context>
    <name>rimu::gui::MagResultPage</name>
    <message>
        <source>Magnetometer calibration: fit and coverage</source>
        <translation>Calibração do magnetômetro: ajuste e cobertura</translation>
    </message>
    <message>
        <source>Every grey region of the map is a direction the field was never seen from; the fit is only trustworthy where the map is coloured.</source>
        <translation>Cada região cinzenta do mapa é uma direção da qual o campo nunca foi visto; o ajuste só é confiável onde o mapa está colorido.</translation>
    </message>
    <message>
        <source>Sphere coverage:</source>
        <translation>Cobertura da esfera:</translation>
    </message>
    <message>
        <source>Largest gap:</source>
        <translation>Maior lacuna:</translation>
    </message>
    <message>
        <source>Fit residual (RMS of |m_cal| − 1):</source>
        <translation>Resíduo do ajuste (RMS de |m_cal| − 1):</translation>
    </message>
    <message>
        <source>Samples:</source>
        <translation>Amostras:</translation>
    </message>
    <message>
        <source>Ca, Cb:</source>
        <translation>Ca, Cb:</translation>
    </message>
    <message>
        <source>longitude of the field direction, °</source>
        <translation>longitude da direção do campo, °</translation>
    </message>
    <message>
        <source>latitude, °</source>
        <translation>latitude, °</translation>
    </message>
    <message>
        <source>log₁₀(1 + samples) per region</source>
        <translation>log₁₀(1 + amostras) por região</translation>
    </message>
    <message>
        <source>time, s</source>
        <translation>tempo, s</translation>
    </message>
    <message>
        <source>before: |m|</source>
        <translation>antes: |m|</translation>
    </message>
    <message>
        <source>after: |Ca·m + Cb|</source>
        <translation>depois: |Ca·m + Cb|</translation>
    </message>
    <message>
        <source>Device id:</source>
        <translation>Identificação do dispositivo:</translation>
    </message>
    <message>
        <source>Saved to:</source>
        <translation>Salvo em:</translation>
    </message>
    <message>
        <source>Fitting the ellipsoid to %1…</source>
        <translation>Ajustando o elipsoide a %1…</translation>
    </message>
    <message>
        <source>Reading %1…</source>
        <translation>Lendo %1…</translation>
    </message>
    <message>
        <source>Fitting…</source>
        <translation>Ajustando…</translation>
    </message>
    <message>
        <source>Fitted %1 samples of %2 from %3.</source>
        <translation>Ajustadas %1 amostras de %2 a partir de %3.</translation>
    </message>
    <message>
        <source>%1 % (%2 of %3 equal-area regions)</source>
        <translation>%1 % (%2 de %3 regiões de área igual)</translation>
    </message>
    <message>
        <source>%1° (a cap around latitude %2°, longitude %3°)</source>
        <translation>%1° (uma calota em torno da latitude %2°, longitude %3°)</translation>
    </message>
    <message>
        <source>%1 (max %2)</source>
        <translation>%1 (máx. %2)</translation>
    </message>
    <message>
        <source>%1 fitted, %2 flagged invalid; field radius %3 %4</source>
        <translation>%1 ajustadas, %2 marcadas como inválidas; raio do campo %3 %4</translation>
    </message>
    <message>
        <source>✕ largest gap</source>
        <translation>✕ maior lacuna</translation>
    </message>
    <message>
        <source>before: |m|, %1</source>
        <translation>antes: |m|, %1</translation>
    </message>
    <message>
        <source>Enter the device id the calibration belongs to.</source>
        <translation>Informe a identificação do dispositivo ao qual a calibração pertence.</translation>
    </message>
    <message>
        <source>Coverage and fit are good: Finish saves the calibration.</source>
        <translation>Cobertura e ajuste estão bons: Concluir salva a calibração.</translation>
    </message>
    <message>
        <source>Finish is disabled: %1</source>
        <translation>Concluir está desativado: %1</translation>
    </message>
    <message>
        <source>Coverage %1 % is below %2 %: turn the board so that the grey regions of the map fill.</source>
        <translation>A cobertura de %1 % está abaixo de %2 %: gire a placa até que as regiões cinzentas do mapa se preencham.</translation>
    </message>
    <message>
        <source>The largest gap (%1°) is wider than %2°: point the board towards the marked direction.</source>
        <translation>A maior lacuna (%1°) é mais larga que %2°: aponte a placa para a direção marcada.</translation>
    </message>
    <message>
        <source>The fit residual %1 is above %2: the samples do not lie on one ellipsoid (a disturbance, a moving magnet, or saturated readings).</source>
        <translation>O resíduo do ajuste %1 está acima de %2: as amostras não estão sobre um único elipsoide (uma perturbação, um ímã em movimento ou leituras saturadas).</translation>
    </message>
    <message>
        <source>%1: no magnetometer stream (lis3mdl, imu or bno055)</source>
        <translation>%1: nenhum fluxo de magnetômetro (lis3mdl, imu ou bno055)</translation>
    </message>
    <message>
        <source>%1: no %2 magnetometer stream</source>
        <translation>%1: nenhum fluxo de magnetômetro %2</translation>
    </message>
</context>
<context>
    <name>rimu::gui::MagSourcePage</name>
    <message>
        <source>Magnetometer sphere sweep</source>
        <translation>Varredura esférica do magnetômetro</translation>
    </message>
    <message>
        <source>Magnetometer calibration: data</source>
        <translation>Calibração do magnetômetro: dados</translation>
    </message>
    <message>
        <source>Fit the hard- and soft-iron calibration m_cal = Ca·m + Cb to a recording in which the board pointed in every direction, or run a sphere sweep on the jig now.</source>
        <translation>Ajuste a calibração de ferro duro e ferro mole m_cal = Ca·m + Cb a uma gravação em que a placa apontou em todas as direções, ou execute agora uma varredura esférica na bancada.</translation>
    </message>
    <message>
        <source>Data</source>
        <translation>Dados</translation>
    </message>
    <message>
        <source>The top turns through a full circle in 20° steps; the base turns a full circle at every step.</source>
        <translation>O topo dá uma volta completa em degraus de 20°; a base dá uma volta completa a cada degrau.</translation>
    </message>
    <message>
        <source>automatic (LIS3MDL first)</source>
        <translation>automático (LIS3MDL primeiro)</translation>
    </message>
    <message>
        <source>Magnetometer:</source>
        <translation>Magnetômetro:</translation>
    </message>
</context>
<context>
    <name>rimu::gui::MainWindow</name>
    <message>
        <source>RIMU Workbench</source>
        <translation>RIMU Workbench</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>Dispositivos</translation>
    </message>
    <message>
        <source>Profile</source>
        <translation>Perfil</translation>
    </message>
    <message>
        <source>Live plots</source>
        <translation>Gráficos ao vivo</translation>
    </message>
    <message>
        <source>3D attitude</source>
        <translation>Atitude 3D</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>Resultados</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Arquivo</translation>
    </message>
    <message>
        <source>&amp;Open session…</source>
        <translation>&amp;Abrir sessão…</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>Abrir sessão</translation>
    </message>
    <message>
        <source>Recordings (*.rimu *.mat *.csv);;All files (*)</source>
        <translation>Gravações (*.rimu *.mat *.csv);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>Recent sessions</source>
        <translation>Sessões recentes</translation>
    </message>
    <message>
        <source>Open &amp;profile…</source>
        <translation>Abrir &amp;perfil…</translation>
    </message>
    <message>
        <source>Ctrl+P</source>
        <translation>Ctrl+P</translation>
    </message>
    <message>
        <source>&amp;Save profile…</source>
        <translation>&amp;Salvar perfil…</translation>
    </message>
    <message>
        <source>Export &amp;CSV…</source>
        <translation>Exportar &amp;CSV…</translation>
    </message>
    <message>
        <source>Export CSV into</source>
        <translation>Exportar CSV para</translation>
    </message>
    <message>
        <source>Export .&amp;mat…</source>
        <translation>Exportar .&amp;mat…</translation>
    </message>
    <message>
        <source>Export .mat</source>
        <translation>Exportar .mat</translation>
    </message>
    <message>
        <source>MATLAB (*.mat)</source>
        <translation>MATLAB (*.mat)</translation>
    </message>
    <message>
        <source>&amp;Report…</source>
        <translation>&amp;Relatório…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+R</source>
        <translation>Ctrl+Shift+R</translation>
    </message>
    <message>
        <source>Report</source>
        <translation>Relatório</translation>
    </message>
    <message>
        <source>PDF (*.pdf);;HTML (*.html)</source>
        <translation>PDF (*.pdf);;HTML (*.html)</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Sair</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>&amp;Executar</translation>
    </message>
    <message>
        <source>&amp;Run profile</source>
        <translation>&amp;Executar perfil</translation>
    </message>
    <message>
        <source>&amp;Abort run</source>
        <translation>&amp;Abortar execução</translation>
    </message>
    <message>
        <source>Start RIMU &amp;stream</source>
        <translation>Iniciar &amp;fluxo da RIMU</translation>
    </message>
    <message>
        <source>S&amp;top RIMU stream</source>
        <translation>Pa&amp;rar fluxo da RIMU</translation>
    </message>
    <message>
        <source>Use the &amp;simulated lab</source>
        <translation>Usar o laboratório &amp;simulado</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>E&amp;xibir</translation>
    </message>
    <message>
        <source>&amp;Pause live plots</source>
        <translation>&amp;Pausar gráficos ao vivo</translation>
    </message>
    <message>
        <source>F8 in the live plots</source>
        <translation>F8 nos gráficos ao vivo</translation>
    </message>
    <message>
        <source>Reset &amp;layout</source>
        <translation>Redefinir &amp;leiaute</translation>
    </message>
    <message>
        <source>Pa&amp;lette</source>
        <translation>Pa&amp;leta</translation>
    </message>
    <message>
        <source>&amp;Light</source>
        <translation>&amp;Clara</translation>
    </message>
    <message>
        <source>&amp;Dark</source>
        <translation>&amp;Escura</translation>
    </message>
    <message>
        <source>&amp;Wizards</source>
        <translation>Assis&amp;tentes</translation>
    </message>
    <message>
        <source>&amp;Magnetometer calibration…</source>
        <translation>Calibração do &amp;magnetômetro…</translation>
    </message>
    <message>
        <source>&amp;Gyroscope calibration…</source>
        <translation>Calibração do &amp;giroscópio…</translation>
    </message>
    <message>
        <source>&amp;Alignment…</source>
        <translation>&amp;Alinhamento…</translation>
    </message>
    <message>
        <source>&amp;Time synchronisation…</source>
        <translation>Sincronização de &amp;tempo…</translation>
    </message>
    <message>
        <source>Parameter &amp;optimisation…</source>
        <translation>&amp;Otimização de parâmetros…</translation>
    </message>
    <message>
        <source>The wizards library is not part of this build</source>
        <translation>A biblioteca de assistentes não faz parte desta compilação</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Ferramentas</translation>
    </message>
    <message>
        <source>&amp;Settings…</source>
        <translation>&amp;Configurações…</translation>
    </message>
    <message>
        <source>Ctrl+,</source>
        <translation>Ctrl+,</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>Aj&amp;uda</translation>
    </message>
    <message>
        <source>&amp;About</source>
        <translation>&amp;Sobre</translation>
    </message>
    <message>
        <source>About RIMU Workbench</source>
        <translation>Sobre o RIMU Workbench</translation>
    </message>
    <message>
        <source>RIMU Workbench %1
The 2-DoF test jig and the redundant IMU board RIMU: profiles, live data, calibration, evaluation and reports.</source>
        <translation>RIMU Workbench %1
A bancada de testes de 2 GdL e a placa de IMU redundante RIMU: perfis, dados ao vivo, calibração, avaliação e relatórios.</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Principal</translation>
    </message>
    <message>
        <source>simulated lab: RIMU on %1, jig on %2</source>
        <translation>laboratório simulado: RIMU em %1, bancada em %2</translation>
    </message>
    <message>
        <source>a run is already going on</source>
        <translation>já há uma execução em andamento</translation>
    </message>
    <message>
        <source>the profile has errors; see the messages under the table</source>
        <translation>o perfil tem erros; veja as mensagens abaixo da tabela</translation>
    </message>
    <message>
        <source>choose the RIMU and the jig port in the devices panel</source>
        <translation>escolha as portas da RIMU e da bancada no painel de dispositivos</translation>
    </message>
    <message>
        <source>running %1 → %2</source>
        <translation>executando %1 → %2</translation>
    </message>
    <message>
        <source>%1 — session %2</source>
        <translation>%1 — sessão %2</translation>
    </message>
    <message>
        <source>%1 does not exist</source>
        <translation>%1 não existe</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n parameter(s) applied to the live filter</source>
        <translation>
            <numerusform>%1: %n parâmetro aplicado ao filtro ao vivo</numerusform>
            <numerusform>%1: %n parâmetros aplicados ao filtro ao vivo</numerusform>
        </translation>
    </message>
    <message>
        <source>RIMU: recording, %1 Hz</source>
        <translation>RIMU: gravando, %1 Hz</translation>
    </message>
    <message>
        <source>jig: running</source>
        <translation>bancada: executando</translation>
    </message>
    <message>
        <source>RIMU: %1, %2 Hz, %3 kB/s</source>
        <translation>RIMU: %1, %2 Hz, %3 kB/s</translation>
    </message>
    <message>
        <source>jig: %1</source>
        <translation>bancada: %1</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Idioma</translation>
    </message>
    <message>
        <source>%1 will be used from the next start.</source>
        <translation>%1 será usado a partir da próxima inicialização.</translation>
    </message>
    <message>
        <source>Run in progress</source>
        <translation>Execução em andamento</translation>
    </message>
    <message>
        <source>A run is going on. Abort it and quit? What was received is kept.</source>
        <translation>Há uma execução em andamento. Abortá-la e sair? O que foi recebido é mantido.</translation>
    </message>
</context>
<context>
    <name>rimu::gui::OptimisationDataPage</name>
    <message>
        <source>Parameter optimisation: data</source>
        <translation>Otimização de parâmetros: dados</translation>
    </message>
    <message>
        <source>Tune on the training sessions, check on the validation sessions; every checked filter in every checked scenario.</source>
        <translation>Ajuste nas sessões de treino, confira nas sessões de validação; cada filtro marcado em cada cenário marcado.</translation>
    </message>
    <message>
        <source>Training sessions</source>
        <translation>Sessões de treino</translation>
    </message>
    <message>
        <source>Validation sessions</source>
        <translation>Sessões de validação</translation>
    </message>
    <message>
        <source>Filters</source>
        <translation>Filtros</translation>
    </message>
    <message>
        <source>Scenarios</source>
        <translation>Cenários</translation>
    </message>
    <message>
        <source>default (quirks fixed)</source>
        <translation>padrão (peculiaridades corrigidas)</translation>
    </message>
    <message>
        <source>dissertation</source>
        <translation>dissertação</translation>
    </message>
    <message>
        <source>Evaluation profile:</source>
        <translation>Perfil de avaliação:</translation>
    </message>
    <message>
        <source>looked for next to each recording</source>
        <translation>procurada ao lado de cada gravação</translation>
    </message>
    <message>
        <source>LIS3MDL calibration:</source>
        <translation>Calibração do LIS3MDL:</translation>
    </message>
</context>
<context>
    <name>rimu::gui::OptimisationMethodPage</name>
    <message>
        <source>Parameter optimisation: method</source>
        <translation>Otimização de parâmetros: método</translation>
    </message>
    <message>
        <source>The exhaustive grid of BruteFit.m for the one-parameter filters, the dissertation&apos;s genetic algorithm for the MEKF, or a local NLopt search.</source>
        <translation>A grade exaustiva de BruteFit.m para os filtros de um parâmetro, o algoritmo genético da dissertação para o MEKF ou uma busca local do NLopt.</translation>
    </message>
    <message>
        <source>automatic (grid for Madgwick, Mahony, CF; GA for the MEKF; NLopt otherwise)</source>
        <translation>automático (grade para Madgwick, Mahony, CF; AG para o MEKF; NLopt nos demais)</translation>
    </message>
    <message>
        <source>exhaustive grid</source>
        <translation>grade exaustiva</translation>
    </message>
    <message>
        <source>genetic algorithm</source>
        <translation>algoritmo genético</translation>
    </message>
    <message>
        <source>NLopt (Subplex)</source>
        <translation>NLopt (Subplex)</translation>
    </message>
    <message>
        <source>Method:</source>
        <translation>Método:</translation>
    </message>
    <message>
        <source>0.01:0.01:3 (the dissertation&apos;s; CF crossover i/3 − 0.001)</source>
        <translation>0.01:0.01:3 (o da dissertação; cruzamento do CF i/3 − 0,001)</translation>
    </message>
    <message>
        <source>Grid FROM:STEP:TO:</source>
        <translation>Grade DE:PASSO:ATÉ:</translation>
    </message>
    <message>
        <source>GA population:</source>
        <translation>População do AG:</translation>
    </message>
    <message>
        <source>GA generations:</source>
        <translation>Gerações do AG:</translation>
    </message>
    <message>
        <source>Seed (GA, NLopt):</source>
        <translation>Semente (AG, NLopt):</translation>
    </message>
    <message>
        <source>NLopt evaluations:</source>
        <translation>Avaliações do NLopt:</translation>
    </message>
    <message>
        <source>all cores</source>
        <translation>todos os núcleos</translation>
    </message>
    <message>
        <source>Threads:</source>
        <translation>Threads:</translation>
    </message>
    <message>
        <source>mean KTE of the three axes</source>
        <translation>KTE média dos três eixos</translation>
    </message>
    <message>
        <source>mean RMSE of the three axes</source>
        <translation>RMSE média dos três eixos</translation>
    </message>
    <message>
        <source>Cost:</source>
        <translation>Custo:</translation>
    </message>
</context>
<context>
    <name>rimu::gui::OptimisationResultPage</name>
    <message>
        <source>Parameter optimisation: results</source>
        <translation>Otimização de parâmetros: resultados</translation>
    </message>
    <message>
        <source>Best parameter and errors per scenario and filter (Table 5 of the dissertation), and the cost against the parameter.</source>
        <translation>Melhor parâmetro e erros por cenário e filtro (Tabela 5 da dissertação), e o custo em função do parâmetro.</translation>
    </message>
    <message>
        <source>scenario</source>
        <translation>cenário</translation>
    </message>
    <message>
        <source>filter</source>
        <translation>filtro</translation>
    </message>
    <message>
        <source>method</source>
        <translation>método</translation>
    </message>
    <message>
        <source>best parameters</source>
        <translation>melhores parâmetros</translation>
    </message>
    <message>
        <source>training KTE, °</source>
        <translation>KTE de treino, °</translation>
    </message>
    <message>
        <source>training RMSE, °</source>
        <translation>RMSE de treino, °</translation>
    </message>
    <message>
        <source>validation KTE, °</source>
        <translation>KTE de validação, °</translation>
    </message>
    <message>
        <source>validation RMSE, °</source>
        <translation>RMSE de validação, °</translation>
    </message>
    <message>
        <source>evaluations</source>
        <translation>avaliações</translation>
    </message>
    <message>
        <source>note</source>
        <translation>observação</translation>
    </message>
    <message>
        <source>parameter value</source>
        <translation>valor do parâmetro</translation>
    </message>
    <message>
        <source>mean KTE over the training sessions, °</source>
        <translation>KTE média nas sessões de treino, °</translation>
    </message>
    <message>
        <source>generation (GA) / evaluation (NLopt)</source>
        <translation>geração (AG) / avaliação (NLopt)</translation>
    </message>
    <message>
        <source>best cost, °</source>
        <translation>melhor custo, °</translation>
    </message>
    <message>
        <source>Apply to live filters</source>
        <translation>Aplicar aos filtros ao vivo</translation>
    </message>
    <message>
        <source>%1 evaluations in %2 s%3; profile %4; training: %5; validation: %6.</source>
        <translation>%1 avaliações em %2 s%3; perfil %4; treino: %5; validação: %6.</translation>
    </message>
    <message>
        <source> (cancelled)</source>
        <translation> (cancelado)</translation>
    </message>
    <message>
        <source>none</source>
        <translation>nenhuma</translation>
    </message>
    <message>
        <source>cancelled: best so far</source>
        <translation>cancelado: melhor até agora</translation>
    </message>
    <message>
        <source>%1, scenario %2</source>
        <translation>%1, cenário %2</translation>
    </message>
    <message>
        <source>No live filters to apply the parameters to.</source>
        <translation>Não há filtros ao vivo aos quais aplicar os parâmetros.</translation>
    </message>
    <message>
        <source>Applied %1 to the live %2 filter.</source>
        <translation>%1 aplicado ao filtro ao vivo %2.</translation>
    </message>
</context>
<context>
    <name>rimu::gui::OptimisationRunPage</name>
    <message>
        <source>Parameter optimisation: running</source>
        <translation>Otimização de parâmetros: em execução</translation>
    </message>
    <message>
        <source>Every evaluation&apos;s cost as it arrives and the best so far; Cancel stops the search and keeps the best point found.</source>
        <translation>O custo de cada avaliação à medida que chega e o melhor até agora; Cancelar interrompe a busca e mantém o melhor ponto encontrado.</translation>
    </message>
    <message>
        <source>evaluation</source>
        <translation>avaliação</translation>
    </message>
    <message>
        <source>cost, °</source>
        <translation>custo, °</translation>
    </message>
    <message>
        <source>cost</source>
        <translation>custo</translation>
    </message>
    <message>
        <source>best so far</source>
        <translation>melhor até agora</translation>
    </message>
    <message>
        <source>Preparing %1 training and %2 validation sessions…</source>
        <translation>Preparando %1 sessões de treino e %2 de validação…</translation>
    </message>
    <message>
        <source>Best so far: %1° (%2 in scenario %3, %4 evaluations)</source>
        <translation>Melhor até agora: %1° (%2 no cenário %3, %4 avaliações)</translation>
    </message>
    <message>
        <source>Cancelled after %1 evaluations (%2 s); the best points so far are kept.</source>
        <translation>Cancelado após %1 avaliações (%2 s); os melhores pontos até agora são mantidos.</translation>
    </message>
    <message>
        <source>Done: %1 evaluations in %2 s.</source>
        <translation>Concluído: %1 avaliações em %2 s.</translation>
    </message>
</context>
<context>
    <name>rimu::gui::OptimisationWizard</name>
    <message>
        <source>Parameter optimisation</source>
        <translation>Otimização de parâmetros</translation>
    </message>
    <message>
        <source>filter &apos;%1&apos; has no default search box; choose another filter or method</source>
        <translation>o filtro &apos;%1&apos; não tem região de busca padrão; escolha outro filtro ou método</translation>
    </message>
    <message>
        <source>no training recording chosen</source>
        <translation>nenhuma gravação de treino escolhida</translation>
    </message>
    <message>
        <source>choose at least one filter and one scenario</source>
        <translation>escolha pelo menos um filtro e um cenário</translation>
    </message>
    <message>
        <source>%1: not a jig run (no jig command list)</source>
        <translation>%1: não é uma execução da bancada (sem lista de comandos da bancada)</translation>
    </message>
    <message>
        <source>%1 in scenario %2</source>
        <translation>%1 no cenário %2</translation>
    </message>
    <message>
        <source>the grid tunes one parameter (madgwick, mahony, cf); use ga or nlopt for &apos;%1&apos;</source>
        <translation>a grade ajusta um parâmetro (madgwick, mahony, cf); use ga ou nlopt para &apos;%1&apos;</translation>
    </message>
    <message>
        <source>method &apos;%1&apos; is not grid, ga or nlopt</source>
        <translation>o método &apos;%1&apos; não é grid, ga nem nlopt</translation>
    </message>
    <message>
        <source>Add…</source>
        <translation>Adicionar…</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Remover</translation>
    </message>
    <message>
        <source>Add recordings</source>
        <translation>Adicionar gravações</translation>
    </message>
    <message>
        <source>Recordings (*.rimu *.mat *.csv);;All files (*)</source>
        <translation>Gravações (*.rimu *.mat *.csv);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>%1: %2 of %3 evaluations, best %4°</source>
        <translation>%1: %2 de %3 avaliações, melhor %4°</translation>
    </message>
</context>
<context>
    <name>rimu::gui::ProfileEditor</name>
    <message>
        <source>profile name</source>
        <translation>nome do perfil</translation>
    </message>
    <message>
        <source>seed </source>
        <translation>semente </translation>
    </message>
    <message>
        <source>Use template</source>
        <translation>Usar modelo</translation>
    </message>
    <message>
        <source>Open…</source>
        <translation>Abrir…</translation>
    </message>
    <message>
        <source>Save…</source>
        <translation>Salvar…</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>Nome:</translation>
    </message>
    <message>
        <source>Add move</source>
        <translation>Adicionar movimento</translation>
    </message>
    <message>
        <source>Add wait</source>
        <translation>Adicionar espera</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Remover</translation>
    </message>
    <message>
        <source>Table</source>
        <translation>Tabela</translation>
    </message>
    <message>
        <source>// JavaScript: move(base°, base°/s, top°, top°/s), wait(ms), repeat(n, fn), random({preset: &quot;slow&quot;}), template(&quot;yaw-steps&quot;) …</source>
        <translation>// JavaScript: move(base°, base°/s, topo°, topo°/s), wait(ms), repeat(n, fn), random({preset: &quot;slow&quot;}), template(&quot;yaw-steps&quot;) …</translation>
    </message>
    <message>
        <source>Apply script (Ctrl+Return)</source>
        <translation>Aplicar script (Ctrl+Enter)</translation>
    </message>
    <message>
        <source>Script from table</source>
        <translation>Script a partir da tabela</translation>
    </message>
    <message>
        <source>Script</source>
        <translation>Script</translation>
    </message>
    <message>
        <source>time [s]</source>
        <translation>tempo [s]</translation>
    </message>
    <message>
        <source>angle [°]</source>
        <translation>ângulo [°]</translation>
    </message>
    <message>
        <source>speed [°/s]</source>
        <translation>velocidade [°/s]</translation>
    </message>
    <message>
        <source>base angle</source>
        <translation>ângulo da base</translation>
    </message>
    <message>
        <source>top angle</source>
        <translation>ângulo do topo</translation>
    </message>
    <message>
        <source>base speed</source>
        <translation>velocidade da base</translation>
    </message>
    <message>
        <source>top speed</source>
        <translation>velocidade do topo</translation>
    </message>
    <message>
        <source>Run on the jig</source>
        <translation>Executar na bancada</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>Abortar</translation>
    </message>
    <message>
        <source>command %v of %m</source>
        <translation>comando %v de %m</translation>
    </message>
    <message>
        <source>%1: cannot be read: %2</source>
        <translation>%1: não pode ser lido: %2</translation>
    </message>
    <message>
        <source>running the script…</source>
        <translation>executando o script…</translation>
    </message>
    <message>
        <source>script</source>
        <translation>script</translation>
    </message>
    <message>
        <source>script: %1</source>
        <translation>script: %1</translation>
    </message>
    <message numerus="yes">
        <source>The profile is valid: %n command(s).</source>
        <translation>
            <numerusform>O perfil é válido: %n comando.</numerusform>
            <numerusform>O perfil é válido: %n comandos.</numerusform>
        </translation>
    </message>
    <message>
        <source>No preview: the profile has errors.</source>
        <translation>Sem prévia: o perfil tem erros.</translation>
    </message>
    <message numerus="yes">
        <source>Total duration %1 s (%n command(s)); ends at base %2°, top %3°</source>
        <translation>
            <numerusform>Duração total %1 s (%n comando); termina com a base em %2° e o topo em %3°</numerusform>
            <numerusform>Duração total %1 s (%n comandos); termina com a base em %2° e o topo em %3°</numerusform>
        </translation>
    </message>
    <message>
        <source>Open profile</source>
        <translation>Abrir perfil</translation>
    </message>
    <message>
        <source>Profiles (*.json *.js);;All files (*)</source>
        <translation>Perfis (*.json *.js);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>Save profile</source>
        <translation>Salvar perfil</translation>
    </message>
    <message>
        <source>Profile (*.json)</source>
        <translation>Perfil (*.json)</translation>
    </message>
    <message>
        <source>saved %1</source>
        <translation>%1 salvo</translation>
    </message>
</context>
<context>
    <name>rimu::gui::ProfileTableModel</name>
    <message>
        <source>error</source>
        <translation>erro</translation>
    </message>
    <message>
        <source>warning</source>
        <translation>aviso</translation>
    </message>
    <message>
        <source>Wait</source>
        <translation>Espera</translation>
    </message>
    <message>
        <source>Move</source>
        <translation>Movimento</translation>
    </message>
    <message>
        <source>Command</source>
        <translation>Comando</translation>
    </message>
    <message>
        <source>Base °</source>
        <translation>Base °</translation>
    </message>
    <message>
        <source>Base °/s</source>
        <translation>Base °/s</translation>
    </message>
    <message>
        <source>Base hold ms</source>
        <translation>Base parada ms</translation>
    </message>
    <message>
        <source>Top °</source>
        <translation>Topo °</translation>
    </message>
    <message>
        <source>Top °/s</source>
        <translation>Topo °/s</translation>
    </message>
    <message>
        <source>Top hold ms</source>
        <translation>Topo parado ms</translation>
    </message>
    <message>
        <source>Wait ms</source>
        <translation>Espera ms</translation>
    </message>
    <message>
        <source>Validation</source>
        <translation>Validação</translation>
    </message>
</context>
<context>
    <name>rimu::gui::ResultsModel</name>
    <message>
        <source>%1 (not applied)</source>
        <translation>%1 (não aplicado)</translation>
    </message>
    <message>
        <source>Filter</source>
        <translation>Filtro</translation>
    </message>
    <message>
        <source>KTE yaw °</source>
        <translation>KTE guinada °</translation>
    </message>
    <message>
        <source>KTE roll °</source>
        <translation>KTE rolagem °</translation>
    </message>
    <message>
        <source>KTE pitch °</source>
        <translation>KTE arfagem °</translation>
    </message>
    <message>
        <source>KTE mean °</source>
        <translation>KTE média °</translation>
    </message>
    <message>
        <source>RMSE yaw °</source>
        <translation>RMSE guinada °</translation>
    </message>
    <message>
        <source>RMSE roll °</source>
        <translation>RMSE rolagem °</translation>
    </message>
    <message>
        <source>RMSE pitch °</source>
        <translation>RMSE arfagem °</translation>
    </message>
    <message>
        <source>RMSE mean °</source>
        <translation>RMSE média °</translation>
    </message>
    <message>
        <source>Lag (samples)</source>
        <translation>Atraso (amostras)</translation>
    </message>
</context>
<context>
    <name>rimu::gui::ResultsView</name>
    <message>
        <source>yaw</source>
        <translation>guinada</translation>
    </message>
    <message>
        <source>roll</source>
        <translation>rolagem</translation>
    </message>
    <message>
        <source>pitch</source>
        <translation>arfagem</translation>
    </message>
    <message>
        <source>%1 is not a jig run (no jig commands): it can be exported but not evaluated against the jig</source>
        <translation>%1 não é uma execução da bancada (sem comandos da bancada): pode ser exportado, mas não avaliado contra a bancada</translation>
    </message>
    <message>
        <source>Open…</source>
        <translation>Abrir…</translation>
    </message>
    <message>
        <source>no recording</source>
        <translation>nenhuma gravação</translation>
    </message>
    <message>
        <source>default profile</source>
        <translation>perfil padrão</translation>
    </message>
    <message>
        <source>dissertation profile</source>
        <translation>perfil da dissertação</translation>
    </message>
    <message>
        <source>Evaluation method: the dissertation&apos;s pipeline exactly, or with its quirks fixed</source>
        <translation>Método de avaliação: o processamento da dissertação exatamente, ou com suas peculiaridades corrigidas</translation>
    </message>
    <message>
        <source>scenario %1</source>
        <translation>cenário %1</translation>
    </message>
    <message>
        <source>inverse variance</source>
        <translation>variância inversa</translation>
    </message>
    <message>
        <source>Sensor combination (scenarios 1 and 6 use the BNO055 magnetometer and need no LIS3MDL calibration)</source>
        <translation>Combinação de sensores (os cenários 1 e 6 usam o magnetômetro do BNO055 e não precisam de calibração do LIS3MDL)</translation>
    </message>
    <message>
        <source>LIS3MDL calibration (optional)</source>
        <translation>Calibração do LIS3MDL (opcional)</translation>
    </message>
    <message>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <source>Evaluate</source>
        <translation>Avaliar</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>Open recording</source>
        <translation>Abrir gravação</translation>
    </message>
    <message>
        <source>Recordings (*.rimu *.mat *.csv);;All files (*)</source>
        <translation>Gravações (*.rimu *.mat *.csv);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>LIS3MDL calibration</source>
        <translation>Calibração do LIS3MDL</translation>
    </message>
    <message>
        <source>Calibrations (*.mat *.csv *.json);;All files (*)</source>
        <translation>Calibrações (*.mat *.csv *.json);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>Table</source>
        <translation>Tabela</translation>
    </message>
    <message>
        <source>Filter:</source>
        <translation>Filtro:</translation>
    </message>
    <message>
        <source>time [s]</source>
        <translation>tempo [s]</translation>
    </message>
    <message>
        <source>Euler angle [°]</source>
        <translation>ângulo de Euler [°]</translation>
    </message>
    <message>
        <source>error [°]</source>
        <translation>erro [°]</translation>
    </message>
    <message>
        <source>Euler and errors</source>
        <translation>Euler e erros</translation>
    </message>
    <message>
        <source>Box plots</source>
        <translation>Diagramas de caixa</translation>
    </message>
    <message>
        <source>Comparison</source>
        <translation>Comparação</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>Exportar CSV…</translation>
    </message>
    <message>
        <source>Export .mat…</source>
        <translation>Exportar .mat…</translation>
    </message>
    <message>
        <source>Save plot…</source>
        <translation>Salvar gráfico…</translation>
    </message>
    <message>
        <source>Report…</source>
        <translation>Relatório…</translation>
    </message>
    <message>
        <source>Export CSV into</source>
        <translation>Exportar CSV para</translation>
    </message>
    <message>
        <source>Export .mat</source>
        <translation>Exportar .mat</translation>
    </message>
    <message>
        <source>MATLAB (*.mat)</source>
        <translation>MATLAB (*.mat)</translation>
    </message>
    <message>
        <source>Save plot</source>
        <translation>Salvar gráfico</translation>
    </message>
    <message>
        <source>PNG (*.png);;PDF (*.pdf);;SVG (*.svg)</source>
        <translation>PNG (*.png);;PDF (*.pdf);;SVG (*.svg)</translation>
    </message>
    <message>
        <source>Report</source>
        <translation>Relatório</translation>
    </message>
    <message>
        <source>PDF (*.pdf);;HTML (*.html)</source>
        <translation>PDF (*.pdf);;HTML (*.html)</translation>
    </message>
    <message>
        <source>an evaluation is running; cancel it first</source>
        <translation>uma avaliação está em andamento; cancele-a primeiro</translation>
    </message>
    <message>
        <source>evaluating %1…</source>
        <translation>avaliando %1…</translation>
    </message>
    <message>
        <source>loading %1…</source>
        <translation>carregando %1…</translation>
    </message>
    <message>
        <source>evaluation cancelled</source>
        <translation>avaliação cancelada</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n filter(s) evaluated with the %2 profile, scenario %3</source>
        <translation>
            <numerusform>%1: %n filtro avaliado com o perfil %2, cenário %3</numerusform>
            <numerusform>%1: %n filtros avaliados com o perfil %2, cenário %3</numerusform>
        </translation>
    </message>
    <message>
        <source>jig %1</source>
        <translation>bancada %1</translation>
    </message>
    <message>
        <source>%1 error</source>
        <translation>erro de %1</translation>
    </message>
    <message>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <source>%1 mean KTE °</source>
        <translation>%1 KTE média °</translation>
    </message>
    <message>
        <source>open a recording first</source>
        <translation>abra uma gravação primeiro</translation>
    </message>
    <message numerus="yes">
        <source>%n CSV file(s) written to %1</source>
        <translation>
            <numerusform>%n arquivo CSV gravado em %1</numerusform>
            <numerusform>%n arquivos CSV gravados em %1</numerusform>
        </translation>
    </message>
    <message>
        <source>written %1</source>
        <translation>%1 gravado</translation>
    </message>
    <message>
        <source>SVG export needs the Qt SVG module, which is not installed here; save as PNG or PDF</source>
        <translation>A exportação SVG precisa do módulo Qt SVG, que não está instalado aqui; salve como PNG ou PDF</translation>
    </message>
    <message>
        <source>%1: unknown plot format (use .png, .pdf or .svg)</source>
        <translation>%1: formato de gráfico desconhecido (use .png, .pdf ou .svg)</translation>
    </message>
    <message>
        <source>%1 cannot be written</source>
        <translation>%1 não pode ser gravado</translation>
    </message>
    <message>
        <source>evaluate a jig run first</source>
        <translation>avalie uma execução da bancada primeiro</translation>
    </message>
    <message>
        <source>%1: a report is .pdf or .html</source>
        <translation>%1: um relatório é .pdf ou .html</translation>
    </message>
    <message>
        <source>building the report…</source>
        <translation>montando o relatório…</translation>
    </message>
    <message>
        <source>RIMU Workbench report</source>
        <translation>Relatório do RIMU Workbench</translation>
    </message>
    <message>
        <source>report written to %1</source>
        <translation>relatório gravado em %1</translation>
    </message>
</context>
<context>
    <name>rimu::gui::RunController</name>
    <message>
        <source>a run is already going on</source>
        <translation>já há uma execução em andamento</translation>
    </message>
    <message>
        <source>RIMU action 0x%1 does not stream samples</source>
        <translation>a ação 0x%1 da RIMU não transmite amostras</translation>
    </message>
    <message>
        <source>the sessions folder %1 cannot be created</source>
        <translation>a pasta de sessões %1 não pode ser criada</translation>
    </message>
</context>
<context>
    <name>rimu::gui::SettingsDialog</name>
    <message>
        <source>Settings</source>
        <translation>Configurações</translation>
    </message>
    <message>
        <source>Light</source>
        <translation>Clara</translation>
    </message>
    <message>
        <source>Dark</source>
        <translation>Escura</translation>
    </message>
    <message>
        <source>empty: the simulated lab when no hardware is attached</source>
        <translation>vazio: o laboratório simulado quando não há hardware conectado</translation>
    </message>
    <message>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <source>Stream the simulated RIMU at start-up</source>
        <translation>Transmitir a RIMU simulada ao iniciar</translation>
    </message>
    <message>
        <source>Language:</source>
        <translation>Idioma:</translation>
    </message>
    <message>
        <source>The language takes effect at the next start.</source>
        <translation>O idioma passa a valer na próxima inicialização.</translation>
    </message>
    <message>
        <source>Palette:</source>
        <translation>Paleta:</translation>
    </message>
    <message>
        <source>Default RIMU port:</source>
        <translation>Porta padrão da RIMU:</translation>
    </message>
    <message>
        <source>Default jig port:</source>
        <translation>Porta padrão da bancada:</translation>
    </message>
    <message>
        <source>Sessions folder:</source>
        <translation>Pasta de sessões:</translation>
    </message>
    <message>
        <source>Sessions folder</source>
        <translation>Pasta de sessões</translation>
    </message>
</context>
<context>
    <name>rimu::gui::SimulatedLab</name>
    <message>
        <source>the simulated lab cannot create its pseudo-terminals: %1</source>
        <translation>o laboratório simulado não consegue criar seus pseudoterminais: %1</translation>
    </message>
</context>
<context>
    <name>rimu::gui::SourceSelector</name>
    <message>
        <source>Recorded session</source>
        <translation>Sessão gravada</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Procurar…</translation>
    </message>
    <message>
        <source>Live run of a generated profile</source>
        <translation>Execução ao vivo de um perfil gerado</translation>
    </message>
    <message>
        <source>On the real lab (otherwise the simulated lab)</source>
        <translation>No laboratório real (senão, no laboratório simulado)</translation>
    </message>
    <message>
        <source>/dev/ttyUSB0 or bt:RIMU</source>
        <translation>/dev/ttyUSB0 ou bt:RIMU</translation>
    </message>
    <message>
        <source>/dev/ttyACM0</source>
        <translation>/dev/ttyACM0</translation>
    </message>
    <message>
        <source>RIMU port:</source>
        <translation>Porta da RIMU:</translation>
    </message>
    <message>
        <source>Jig port:</source>
        <translation>Porta da bancada:</translation>
    </message>
    <message>
        <source>%1 (%2 commands, %3 s)</source>
        <translation>%1 (%2 comandos, %3 s)</translation>
    </message>
    <message>
        <source>Enter the RIMU and the jig port for a run on the real lab.</source>
        <translation>Informe as portas da RIMU e da bancada para uma execução no laboratório real.</translation>
    </message>
    <message>
        <source>Choose a recorded session.</source>
        <translation>Escolha uma sessão gravada.</translation>
    </message>
    <message>
        <source>%1: no such file.</source>
        <translation>%1: arquivo inexistente.</translation>
    </message>
    <message>
        <source>Open a recording</source>
        <translation>Abrir uma gravação</translation>
    </message>
    <message>
        <source>Recordings (*.rimu *.mat *.csv);;All files (*)</source>
        <translation>Gravações (*.rimu *.mat *.csv);;Todos os arquivos (*)</translation>
    </message>
</context>
<context>
    <name>rimu::gui::TaskRunner</name>
    <message>
        <source>the computation failed: %1</source>
        <translation>o cálculo falhou: %1</translation>
    </message>
    <message>
        <source>the computation failed</source>
        <translation>o cálculo falhou</translation>
    </message>
</context>
<context>
    <name>rimu::gui::TimeSyncResultPage</name>
    <message>
        <source>Time synchronisation</source>
        <translation>Sincronização de tempo</translation>
    </message>
    <message>
        <source>The jig&apos;s replies against the reconstructed command starts: one clock rate and offset fitted to all replies, and what is left of each command&apos;s timing.</source>
        <translation>As respostas da bancada em função dos inícios de comando reconstruídos: uma taxa de relógio e um deslocamento ajustados a todas as respostas, e o que resta da temporização de cada comando.</translation>
    </message>
    <message>
        <source>Lag of the estimate:</source>
        <translation>Atraso da estimativa:</translation>
    </message>
    <message>
        <source>Reply clock:</source>
        <translation>Relógio das respostas:</translation>
    </message>
    <message>
        <source>Run length:</source>
        <translation>Duração da execução:</translation>
    </message>
    <message>
        <source>Residual timing:</source>
        <translation>Temporização residual:</translation>
    </message>
    <message>
        <source>command</source>
        <translation>comando</translation>
    </message>
    <message>
        <source>ms</source>
        <translation>ms</translation>
    </message>
    <message>
        <source>nominal start, s</source>
        <translation>início nominal, s</translation>
    </message>
    <message>
        <source>reply start, s</source>
        <translation>início pela resposta, s</translation>
    </message>
    <message>
        <source>nominal length, s</source>
        <translation>duração nominal, s</translation>
    </message>
    <message>
        <source>measured length, s</source>
        <translation>duração medida, s</translation>
    </message>
    <message>
        <source>scale</source>
        <translation>escala</translation>
    </message>
    <message>
        <source>residual, ms</source>
        <translation>resíduo, ms</translation>
    </message>
    <message>
        <source>Timing %1…</source>
        <translation>Temporizando %1…</translation>
    </message>
    <message>
        <source>%1 commands of %2.</source>
        <translation>%1 comandos de %2.</translation>
    </message>
    <message>
        <source>%1 s (%2 samples of the %3 estimate; negative: the estimate led)</source>
        <translation>%1 s (%2 amostras da estimativa %3; negativo: a estimativa adiantou-se)</translation>
    </message>
    <message>
        <source>rate %1, offset %2 ms; ratio(2) %3</source>
        <translation>taxa %1, deslocamento %2 ms; ratio(2) %3</translation>
    </message>
    <message>
        <source>&apos;E&apos; − &apos;S&apos; measured %1 s, reconstructed %2 s</source>
        <translation>&apos;E&apos; − &apos;S&apos; medido %1 s, reconstruído %2 s</translation>
    </message>
    <message>
        <source>%1 ms σ of the replies about the fit; measured − nominal length %2 ± %3 ms</source>
        <translation>%1 ms de σ das respostas em torno do ajuste; duração medida − nominal %2 ± %3 ms</translation>
    </message>
    <message>
        <source>reply start − fitted clock</source>
        <translation>início pela resposta − relógio ajustado</translation>
    </message>
    <message>
        <source>measured − nominal length</source>
        <translation>duração medida − nominal</translation>
    </message>
    <message>
        <source>Reading %1…</source>
        <translation>Lendo %1…</translation>
    </message>
    <message>
        <source>%1: not a jig run (no jig command list)</source>
        <translation>%1: não é uma execução da bancada (sem lista de comandos da bancada)</translation>
    </message>
    <message>
        <source>Lag of the %1 estimate…</source>
        <translation>Atraso da estimativa %1…</translation>
    </message>
</context>
<context>
    <name>rimu::gui::TimeSyncWizard</name>
    <message>
        <source>Time synchronisation</source>
        <translation>Sincronização de tempo</translation>
    </message>
    <message>
        <source>Time synchronisation: data</source>
        <translation>Sincronização de tempo: dados</translation>
    </message>
    <message>
        <source>Any jig run with the jig&apos;s replies: a recorded session or a profile run now.</source>
        <translation>Qualquer execução da bancada com as respostas da bancada: uma sessão gravada ou um perfil executado agora.</translation>
    </message>
    <message>
        <source>Jig run</source>
        <translation>Execução da bancada</translation>
    </message>
    <message>
        <source>Evaluation:</source>
        <translation>Avaliação:</translation>
    </message>
</context>
<context>
    <name>rimu::gui::WizardSupport</name>
    <message>
        <source>%1: cannot create the calibration folder</source>
        <translation>%1: não é possível criar a pasta de calibração</translation>
    </message>
    <message>
        <source>%1: cannot write the file (%2)</source>
        <translation>%1: não é possível gravar o arquivo (%2)</translation>
    </message>
    <message>
        <source>iv — inverse-variance weights of all sensors</source>
        <translation>iv — pesos de variância inversa de todos os sensores</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>média</translation>
    </message>
    <message>
        <source>%1 — gyro %2, acc %3, mag %4</source>
        <translation>%1 — giro %2, acel %3, mag %4</translation>
    </message>
</context>
<context>
    <name>rimu::widgets::AttitudeWidget2D</name>
    <message>
        <source>Top (x right, y up)</source>
        <translation>Topo (x à direita, y para cima)</translation>
    </message>
    <message>
        <source>Front (x right, z up)</source>
        <translation>Frente (x à direita, z para cima)</translation>
    </message>
    <message>
        <source>Side (y right, z up)</source>
        <translation>Lado (y à direita, z para cima)</translation>
    </message>
    <message>
        <source>yaw %1°  roll %2°  pitch %3°</source>
        <translation>guinada %1°  rolagem %2°  arfagem %3°</translation>
    </message>
    <message>
        <source>Board attitude (2D view: no OpenGL here). Wheel zooms, double click resets.</source>
        <translation>Atitude da placa (vista 2D: sem OpenGL aqui). A roda aproxima, clique duplo redefine.</translation>
    </message>
    <message>
        <source>Estimate (w, x, y, z)</source>
        <translation>Estimativa (w, x, y, z)</translation>
    </message>
    <message>
        <source>Reference (w, x, y, z)</source>
        <translation>Referência (w, x, y, z)</translation>
    </message>
    <message>
        <source>Angle between them: %1°</source>
        <translation>Ângulo entre elas: %1°</translation>
    </message>
</context>
<context>
    <name>rimu::widgets::ErrorBoxPlot</name>
    <message>
        <source>Errors</source>
        <translation>Erros</translation>
    </message>
    <message>
        <source>Outliers</source>
        <translation>Valores atípicos</translation>
    </message>
    <message>
        <source>%1 (no data)</source>
        <translation>%1 (sem dados)</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Erro</translation>
    </message>
    <message>
        <source>Error (%1)</source>
        <translation>Erro (%1)</translation>
    </message>
    <message>
        <source>%1
n = %2
median %3 %9
quartiles %4 … %5 %9
whiskers %6 … %7 %9
outliers %8</source>
        <translation>%1
n = %2
mediana %3 %9
quartis %4 … %5 %9
bigodes %6 … %7 %9
valores atípicos %8</translation>
    </message>
</context>
<context>
    <name>rimu::widgets::LivePlot</name>
    <message>
        <source>Time (s)</source>
        <translation>Tempo (s)</translation>
    </message>
    <message>
        <source>Click a channel in the legend to hide or show it; pause (Space) to zoom and pan</source>
        <translation>Clique num canal da legenda para ocultá-lo ou mostrá-lo; pause (Espaço) para aproximar e deslocar</translation>
    </message>
    <message>
        <source>n/a</source>
        <translation>n/d</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: %2 %3</source>
        <translation>%1: %2 %3</translation>
    </message>
    <message>
        <source>t = %1 s</source>
        <translation>t = %1 s</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pausar</translation>
    </message>
    <message>
        <source>Reset view</source>
        <translation>Redefinir vista</translation>
    </message>
    <message>
        <source>Show cursor</source>
        <translation>Mostrar cursor</translation>
    </message>
    <message>
        <source>Channels</source>
        <translation>Canais</translation>
    </message>
    <message>
        <source>Show all</source>
        <translation>Mostrar todos</translation>
    </message>
</context>
</TS>
