<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>main</name>
    <message>
        <location filename="../app/gui/specscan_main.cpp" line="+166"/>
        <source>SpecScan: robotic line-scan inspection of glossy free-form parts.</source>
        <translation>SpecScan：光泽自由曲面零件的机器人线扫描检测。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Mesh or CAD file to open, or a demo part (demo:mirror, demo:mouse, demo:bottle, demo:ycb-bottle).</source>
        <translation>要打开的网格或 CAD 文件，或演示零件（demo:mirror、demo:mouse、demo:bottle、demo:ycb-bottle）。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>[mesh]</source>
        <translation>[网格]</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>User interface language, e.g. de or zh_CN.</source>
        <translation>界面语言，例如 de 或 zh_CN。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>language</source>
        <translation>语言</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Cell description file (robot, camera, light) for the cell to use.</source>
        <translation>所用检测单元的描述文件（机器人、相机、光源）。</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+25"/>
        <source>file</source>
        <translation>文件</translation>
    </message>
    <message>
        <location line="-22"/>
        <source>Render benchmark: open demo:mirror, plan it, orbit the camera for the given number of frames and print one JSON line.</source>
        <translation>渲染基准测试：打开 demo:mirror 并规划，相机按给定帧数环绕零件，输出一行 JSON。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>frames</source>
        <translation>帧数</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Sample count of the benchmark&apos;s large plan (default 1000000).</source>
        <translation>基准测试大规划的采样点数（默认 1000000）。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>count</source>
        <translation>数量</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Part on the simulated cell&apos;s table (default demo:mirror).</source>
        <translation>仿真工作站工作台上的零件（默认 demo:mirror）。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>mesh</source>
        <translation>网格</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Records database (runs, reviews, accounts); default %1.</source>
        <translation>记录数据库（运行、复核、账户）；默认 %1。</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Only one mesh can be opened at a time.</source>
        <translation>一次只能打开一个网格。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>The cell file %1 does not exist.</source>
        <translation>单元文件 %1 不存在。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The cell file %1 cannot be read.</source>
        <translation>无法读取单元文件 %1。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>SpecScan</source>
        <translation>SpecScan</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>--bench-render needs a positive number of frames.</source>
        <translation>--bench-render 需要一个正的帧数。</translation>
    </message>
</context>
<context>
    <name>specscan::ui::AboutDialog</name>
    <message>
        <location filename="../ui/main/about_dialog.cpp" line="+23"/>
        <source>About SpecScan</source>
        <translation>关于 SpecScan</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Robotic line-scan inspection of glossy free-form parts.</source>
        <translation>光泽自由曲面零件的机器人线扫描检测。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Build:</source>
        <translation>构建：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Libraries:</source>
        <translation>程序库：</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>License:</source>
        <translation>许可证：</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Copyright 2026 the SpecScan developers. Proprietary software, all rights reserved (see LICENSE); the libraries above keep their own licenses.</source>
        <translation>版权所有 2026 SpecScan 开发者。专有软件，保留所有权利（见 LICENSE）；上述程序库保留各自的许可证。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Data credits:</source>
        <translation>数据来源：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>YCB mustard bottle (demo:ycb-bottle) from the YCB Object and Model Set, CC BY 4.0</source>
        <translation>YCB 芥末瓶（demo:ycb-bottle）来自 YCB Object and Model Set，CC BY 4.0</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Copy to Clipboard</source>
        <translation>复制到剪贴板</translation>
    </message>
</context>
<context>
    <name>specscan::ui::AccessControl</name>
    <message>
        <location filename="../ui/users/access_control.cpp" line="+50"/>
        <source>%1 (%2)</source>
        <translation>%1（%2）</translation>
    </message>
    <message>
        <location line="+18"/>
        <location line="+13"/>
        <source>No user accounts are available: the records database is not open.</source>
        <translation>没有可用的用户账户：记录数据库未打开。</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Permission denied: no user accounts are available to allow “%1”.</source>
        <translation>权限被拒绝：没有可用的用户账户来允许“%1”。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Permission denied: %1 may not %2 (needs the permission “%3”).</source>
        <translation>权限被拒绝：%1 无权%2（需要权限“%3”）。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Permission denied: log in to %1.</source>
        <translation>权限被拒绝：请先登录，然后才能%1。</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Operator</source>
        <translation>操作员</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Engineer</source>
        <translation>工程师</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Admin</source>
        <translation>管理员</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The account is locked until %1 after too many wrong passwords. An admin can unlock it.</source>
        <translation>由于密码错误次数过多，该账户已锁定至 %1。管理员可以将其解锁。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Wrong user name or password.</source>
        <translation>用户名或密码错误。</translation>
    </message>
</context>
<context>
    <name>specscan::ui::CellHeader</name>
    <message>
        <location filename="../ui/cell/cell_header.cpp" line="+172"/>
        <location line="+72"/>
        <source>Disconnected</source>
        <translation>已断开</translation>
    </message>
    <message>
        <location line="-70"/>
        <location line="+161"/>
        <source>Connecting</source>
        <translation>正在连接</translation>
    </message>
    <message>
        <location line="-159"/>
        <source>Connected</source>
        <translation>已连接</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reconnecting</source>
        <translation>正在重新连接</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fault</source>
        <translation>故障</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+80"/>
        <source>Unknown</source>
        <translation>未知</translation>
    </message>
    <message>
        <location line="-74"/>
        <source>Normal</source>
        <translation>正常</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reduced</source>
        <translation>缩减</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Protective stop</source>
        <translation>保护性停止</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Recovery</source>
        <translation>恢复</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Safeguard stop</source>
        <translation>安全防护停止</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>System emergency stop</source>
        <translation>系统紧急停止</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Robot emergency stop</source>
        <translation>机器人紧急停止</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Safety violation</source>
        <translation>安全违规</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Safety fault</source>
        <translation>安全故障</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Validate joint id</source>
        <translation>验证关节 ID</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Automatic mode safeguard stop</source>
        <translation>自动模式安全防护停止</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Three-position enabling stop</source>
        <translation>三位使能停止</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Undefined safety mode</source>
        <translation>未定义的安全模式</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>System e-stop</source>
        <translation>系统急停</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Robot e-stop</source>
        <translation>机器人急停</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Violation</source>
        <translation>违规</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Validate joints</source>
        <translation>验证关节</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Auto safeguard stop</source>
        <translation>自动防护停止</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Enabling stop</source>
        <translation>使能停止</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Undefined</source>
        <translation>未定义</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>No controller</source>
        <translation>无控制器</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Confirm safety</source>
        <translation>确认安全</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Booting</source>
        <translation>正在启动</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Power off</source>
        <translation>已断电</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Power on</source>
        <translation>已上电</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Idle</source>
        <translation>空闲</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Backdrive</source>
        <translation>反向驱动</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Running</source>
        <translation>运行中</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Updating firmware</source>
        <translation>正在更新固件</translation>
    </message>
    <message>
        <location line="+49"/>
        <source>NO CELL</source>
        <translation>无工作站</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>NONE</source>
        <translation>无</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>SIMULATED CELL</source>
        <translation>仿真工作站</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>SIM</source>
        <translation>仿真</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>REAL CELL</source>
        <translation>真实工作站</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>REAL</source>
        <translation>真实</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Every device is a simulator: nothing moves, images are rendered.</source>
        <translation>所有设备均为仿真器：不会有任何运动，图像由渲染生成。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Real devices are connected: the robot moves.</source>
        <translation>已连接真实设备：机器人会运动。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Emergency stop</source>
        <translation>紧急停止</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Stopped (safety)</source>
        <translation>已停止（安全）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Device fault</source>
        <translation>设备故障</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>No devices</source>
        <translation>无设备</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Ready</source>
        <translation>就绪</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Robot moving</source>
        <translation>机器人运动中</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Cell: %1</source>
        <translation>工作站：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stopped</source>
        <translation>已停止</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Safety: %1</source>
        <translation>安全：%1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Robot safety mode: %1</source>
        <translation>机器人安全模式：%1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>EMERGENCY STOP</source>
        <translation>紧急停止</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PROTECTIVE STOP</source>
        <translation>保护性停止</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No stop</source>
        <translation>无停止</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1
A protective stop is never reset automatically: remove the cause, then unlock it deliberately in the Devices panel.</source>
        <translation>%1
保护性停止不会自动复位：请先排除原因，再在“设备”面板中有意识地解锁。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Remote</source>
        <translation>远程</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Local</source>
        <translation>本地</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The controller accepts commands from SpecScan.</source>
        <translation>控制器接受来自 SpecScan 的命令。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The teach pendant has control: SpecScan cannot move the robot.</source>
        <translation>示教器拥有控制权：SpecScan 无法移动机器人。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Speed %1</source>
        <translation>速度 %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Safety: —</source>
        <translation>安全：—</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stop: —</source>
        <translation>停止：—</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No robot state: the robot is not connected.</source>
        <translation>无机器人状态：机器人未连接。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Control: —</source>
        <translation>控制：—</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Speed —</source>
        <translation>速度 —</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+2"/>
        <source>Robot</source>
        <translation>机器人</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>Line camera</source>
        <translation>线扫相机</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+2"/>
        <source>Light</source>
        <translation>光源</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>Depth camera</source>
        <translation>深度相机</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Line</source>
        <translation>线扫</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Depth</source>
        <translation>深度</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Not configured</source>
        <translation>未配置</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Next step: %1</source>
        <translation>下一步：%1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Recipe: none</source>
        <translation>配方：无</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Recipe: %1 v%2</source>
        <translation>配方：%1 v%2</translation>
    </message>
</context>
<context>
    <name>specscan::ui::DevicesDock</name>
    <message>
        <location filename="../ui/cell/devices_dock.cpp" line="+99"/>
        <location line="+8"/>
        <source>Unlock Protective Stop</source>
        <translation>解锁保护性停止</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>Unlock the protective stop only after the cause has been removed and the cell is clear. Unlock now?</source>
        <translation>只有在原因已排除且工作站内无人无物时才能解锁保护性停止。现在解锁吗？</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>unlock the protective stop</source>
        <translation>解锁保护性停止</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>Devices</source>
        <translation>设备</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Robot</source>
        <translation>机器人</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Line camera</source>
        <translation>线扫相机</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Light</source>
        <translation>光源</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Depth camera</source>
        <translation>深度相机</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Unlock Protective Stop...</source>
        <translation>解锁保护性停止...</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Sensor %1 px, max. line rate %2 kHz, exposure %3–%4 µs</source>
        <translation>传感器 %1 像素，最大行频 %2 kHz，曝光 %3–%4 µs</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1 × %2 px, fx %3, fy %4, cx %5, cy %6 px, range %7–%8 m</source>
        <translation>%1 × %2 像素，fx %3，fy %4，cx %5，cy %6 像素，范围 %7–%8 m</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Not configured in this cell.</source>
        <translation>此工作站中未配置。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>simulated (%1)</source>
        <translation>仿真（%1）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>real (%1)</source>
        <translation>真实（%1）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 — driver: %2</source>
        <translation>%1 — 驱动：%2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Next step: %1</source>
        <translation>下一步：%1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Reconnect</source>
        <translation>重新连接</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Connect</source>
        <translation>连接</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Robot mode: %1
Safety mode: %2
Joints (deg): %3
TCP (mm): %4, %5, %6
TCP rotation vector (rad): %7, %8, %9</source>
        <translation>机器人模式：%1
安全模式：%2
关节（度）：%3
TCP（mm）：%4, %5, %6
TCP 旋转向量（rad）：%7, %8, %9</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>No robot state (not connected).</source>
        <translation>无机器人状态（未连接）。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Speed %1 %</source>
        <translation>速度 %1 %</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: %2 px at %3 kHz, exposure %4 µs
Frames %5, lines %6, incomplete %7, dropped %8</source>
        <translation>%1：%2 像素，%3 kHz，曝光 %4 µs
帧 %5，行 %6，不完整 %7，丢弃 %8</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Acquiring</source>
        <translation>正在采集</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Idle</source>
        <translation>空闲</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Mode: %1, brightness %2 %, %3</source>
        <translation>模式：%1，亮度 %2 %，%3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>continuous</source>
        <translation>常亮</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>pulse</source>
        <translation>脉冲</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>on</source>
        <translation>开</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>enabled, dark</source>
        <translation>已启用，未亮</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>off</source>
        <translation>关</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fault: %1</source>
        <translation>故障：%1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Warning: %1</source>
        <translation>警告：%1</translation>
    </message>
</context>
<context>
    <name>specscan::ui::Error</name>
    <message>
        <location filename="../ui/main/error_text.cpp" line="+13"/>
        <source>A parameter is out of its valid range.</source>
        <translation>某个参数超出有效范围。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The file or part does not exist.</source>
        <translation>文件或零件不存在。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The file exists but cannot be read.</source>
        <translation>文件存在，但无法读取。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>SpecScan cannot read this file type.</source>
        <translation>SpecScan 无法读取此文件类型。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The file is damaged or not what its name says.</source>
        <translation>文件已损坏，或与其名称所示的格式不符。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The file contains no usable geometry.</source>
        <translation>文件不包含可用的几何数据。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The part is larger than the configured limit.</source>
        <translation>零件超出了设定的上限。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Cancelled.</source>
        <translation>已取消。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reading or writing failed at the system level.</source>
        <translation>系统级读写失败。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>A device reported a fault.</source>
        <translation>设备报告了故障。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The operation timed out.</source>
        <translation>操作超时。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Your role does not allow this action.</source>
        <translation>您的角色不允许执行此操作。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>An internal error occurred.</source>
        <translation>发生内部错误。</translation>
    </message>
</context>
<context>
    <name>specscan::ui::FirstAdminDialog</name>
    <message>
        <location filename="../ui/users/first_admin_dialog.cpp" line="+97"/>
        <source>The user name must be 1 to 64 characters: letters A–Z, digits, dot, underscore or hyphen.</source>
        <translation>用户名必须为 1 至 64 个字符：字母 A–Z、数字、点、下划线或连字符。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The password must have at least %1 characters.</source>
        <translation>密码至少需要 %1 个字符。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The password must not be the user name.</source>
        <translation>密码不能与用户名相同。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The two passwords differ. Type the same password twice.</source>
        <translation>两次输入的密码不一致。请输入两次相同的密码。</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Create the Administrator</source>
        <translation>创建管理员</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>This is the first start of SpecScan on this cell: there are no user accounts yet. Create the administrator, who then creates the accounts of operators and engineers.</source>
        <translation>这是 SpecScan 在此工作站上首次启动：尚无任何用户账户。请创建管理员，再由管理员为操作员和工程师创建账户。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Password rules: at least %1 characters, not the user name. Five wrong passwords in a row lock an account for %2 minutes.</source>
        <translation>密码规则：至少 %1 个字符，不能与用户名相同。连续五次输错密码将锁定账户 %2 分钟。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;User name:</source>
        <translation>用户名(&amp;U)：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Password:</source>
        <translation>密码(&amp;P)：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Repeat password:</source>
        <translation>重复密码(&amp;R)：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Create</source>
        <translation>创建</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
</context>
<context>
    <name>specscan::ui::HelpBrowser</name>
    <message>
        <location filename="../ui/main/main_window_records.cpp" line="+347"/>
        <location filename="../ui/users/help_browser.cpp" line="+100"/>
        <source>&amp;User Guide</source>
        <translation>用户指南(&amp;U)</translation>
    </message>
    <message>
        <location line="+1"/>
        <location filename="../ui/users/help_browser.cpp" line="+1"/>
        <source>Open the SpecScan user guide</source>
        <translation>打开 SpecScan 用户指南</translation>
    </message>
    <message>
        <location filename="../ui/users/help_browser.cpp" line="-28"/>
        <source>The user guide could not be read.</source>
        <translation>无法读取用户指南。</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>SpecScan User Guide</source>
        <translation>SpecScan 用户指南</translation>
    </message>
</context>
<context>
    <name>specscan::ui::HistoryPage</name>
    <message>
        <location filename="../ui/history/history_page.cpp" line="+65"/>
        <location line="+361"/>
        <source>Pass</source>
        <translation>合格</translation>
    </message>
    <message>
        <location line="-359"/>
        <source>FAIL</source>
        <translation>不合格</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+357"/>
        <source>Undecided</source>
        <translation>未判定</translation>
    </message>
    <message>
        <location line="-353"/>
        <source>Interrupted</source>
        <translation>已中断</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+353"/>
        <source>Processing</source>
        <translation>处理中</translation>
    </message>
    <message>
        <location line="-351"/>
        <location line="+352"/>
        <source>Completed</source>
        <translation>已完成</translation>
    </message>
    <message>
        <location line="-350"/>
        <location line="+351"/>
        <source>Aborted</source>
        <translation>已中止</translation>
    </message>
    <message>
        <location line="-349"/>
        <location line="+350"/>
        <source>Failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <location line="-343"/>
        <source>%1: %2 (%3)</source>
        <translation>%1：%2（%3）</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Created</source>
        <translation>创建时间</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Serial</source>
        <translation>序列号</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Lot</source>
        <translation>批次</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Part number</source>
        <translation>零件号</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Recipe</source>
        <translation>配方</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>State</source>
        <translation>状态</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Verdict</source>
        <translation>判定</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Defects</source>
        <translation>缺陷</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cycle time</source>
        <translation>节拍时间</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cell</source>
        <translation>工作站</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>%1@%2</source>
        <translation>%1@%2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 (reviewed)</source>
        <translation>%1（已复核）</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>–</source>
        <translation>–</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>SIMULATED</source>
        <translation>仿真</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Real</source>
        <translation>真实</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>Result id: %1</source>
        <translation>结果编号：%1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Reviewed by %1 at %2; automatic verdict: %3</source>
        <translation>由 %1 于 %2 复核；自动判定：%3</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Partial: not every patch was scanned</source>
        <translation>不完整：并非所有扫描块都已扫描</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Recorded on the simulated cell</source>
        <translation>在仿真工作站上记录</translation>
    </message>
    <message>
        <location line="+187"/>
        <source>From</source>
        <translation>从</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>To</source>
        <translation>至</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Only runs created on or after this local date</source>
        <translation>仅显示在此本地日期当天或之后创建的运行</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Only runs created on or before this local date</source>
        <translation>仅显示在此本地日期当天或之前创建的运行</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Serial</source>
        <translation>序列号(&amp;S)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Lot</source>
        <translation>批次(&amp;L)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Part number</source>
        <translation>零件号(&amp;P)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Recipe</source>
        <translation>配方(&amp;R)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Verdict</source>
        <translation>判定(&amp;D)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>S&amp;tate</source>
        <translation>状态(&amp;A)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>any</source>
        <translation>任意</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Exact serial number</source>
        <translation>完整序列号</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Exact lot number</source>
        <translation>完整批次号</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Exact part number (product id)</source>
        <translation>完整零件号（产品编号）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Exact recipe id (the part number the recipe is for)</source>
        <translation>完整配方编号（该配方所对应的零件号）</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+5"/>
        <source>Any</source>
        <translation>全部</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>Fail</source>
        <translation>不合格</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The verdict that counts: the reviewed one, else the automatic one</source>
        <translation>有效判定：以复核判定为准，否则为自动判定</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Interrupted only</source>
        <translation>仅已中断</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Refresh</source>
        <translation>刷新</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Open (read-only)</source>
        <translation>打开（只读）(&amp;O)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reopen the selected run for viewing; nothing can be changed</source>
        <translation>重新打开所选运行以供查看；无法进行任何更改</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PDF &amp;report…</source>
        <translation>PDF 报告(&amp;B)…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Write the inspection report of the selected run as PDF</source>
        <translation>将所选运行的检测报告写出为 PDF</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Export</source>
        <translation>导出(&amp;X)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export the runs shown, or their defects, for spreadsheets and MES imports</source>
        <translation>导出所显示的运行或其缺陷，用于电子表格和 MES 导入</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Runs as CSV…</source>
        <translation>运行导出为 CSV…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Runs as JSON…</source>
        <translation>运行导出为 JSON…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Defects as CSV…</source>
        <translation>缺陷导出为 CSV…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Defects as JSON…</source>
        <translation>缺陷导出为 JSON…</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <location line="+13"/>
        <location line="+109"/>
        <location line="+31"/>
        <source>%n run(s)</source>
        <translation>
            <numerusform>%n 次运行</numerusform>
        </translation>
    </message>
    <message>
        <location line="-30"/>
        <location line="+117"/>
        <location line="+47"/>
        <source>No records database is open.</source>
        <translation>未打开记录数据库。</translation>
    </message>
    <message>
        <location line="-149"/>
        <source>Could not read the runs</source>
        <translation>无法读取运行记录</translation>
    </message>
    <message>
        <location line="+93"/>
        <source>Save the PDF report</source>
        <translation>保存 PDF 报告</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PDF documents (*.pdf)</source>
        <translation>PDF 文档 (*.pdf)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Select a run first.</source>
        <translation>请先选择一个运行。</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+45"/>
        <source>No file name given.</source>
        <translation>未指定文件名。</translation>
    </message>
    <message>
        <location line="-35"/>
        <source>Writing the report of %1…</source>
        <translation>正在写出 %1 的报告…</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The report was not written</source>
        <translation>报告未写出</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Report written: %1</source>
        <translation>报告已写出：%1</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Export the runs</source>
        <translation>导出运行</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Export the defects</source>
        <translation>导出缺陷</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CSV files (*.csv)</source>
        <translation>CSV 文件 (*.csv)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>JSON files (*.json)</source>
        <translation>JSON 文件 (*.json)</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Exporting to %1…</source>
        <translation>正在导出到 %1…</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>The export was not written</source>
        <translation>导出未写出</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Exported: %1</source>
        <translation>已导出：%1</translation>
    </message>
</context>
<context>
    <name>specscan::ui::LiveImageDock</name>
    <message>
        <location filename="../ui/scan/line_image_view.cpp" line="+122"/>
        <source>No frame yet. The newest frame of the line camera appears here during a scan.</source>
        <translation>尚无图像。扫描期间此处显示线扫相机的最新图像。</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Frame</source>
        <translation>图像</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 × %2 px, %3 bit</source>
        <translation>%1 × %2 像素，%3 位</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Exposure</source>
        <translation>曝光</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 µs</source>
        <translation>%1 µs</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Line rate</source>
        <translation>行频</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Frames</source>
        <translation>图像数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dropped frames</source>
        <translation>丢弃的图像</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Missing lines</source>
        <translation>缺失的行</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Display</source>
        <translation>显示</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>values %1 to %2 stretched</source>
        <translation>值 %1 至 %2 拉伸显示</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Live Image</source>
        <translation>实时图像</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Wheel: zoom, drag: pan, double-click: fit</source>
        <translation>滚轮：缩放，拖动：平移，双击：适应窗口</translation>
    </message>
</context>
<context>
    <name>specscan::ui::LocaliseDock</name>
    <message>
        <location filename="../ui/localise/localise_dock.cpp" line="+164"/>
        <source>Localisation failed</source>
        <translation>定位失败</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Cancelled.</source>
        <translation>已取消。</translation>
    </message>
    <message>
        <location line="+91"/>
        <source>Part placed at Δx %1 mm, Δy %2 mm, Δyaw %3° from nominal (the localisation should find this).</source>
        <translation>工件已放置在距名义位姿 Δx %1 mm、Δy %2 mm、Δ偏航 %3° 处（定位应能找到该偏移）。</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Accepted for the scan: x %1, y %2, z %3 mm, yaw %4°</source>
        <translation>已采用于扫描：x %1、y %2、z %3 mm，偏航 %4°</translation>
    </message>
    <message>
        <location line="+22"/>
        <location line="+192"/>
        <source>No pose accepted yet: the scan needs an accepted pose.</source>
        <translation>尚未采用位姿：扫描需要一个已采用的位姿。</translation>
    </message>
    <message>
        <location line="-164"/>
        <source>OK: the part was found</source>
        <translation>正常：已找到工件</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No table plane</source>
        <translation>未找到台面平面</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No hole: the part is not where it should be</source>
        <translation>无孔洞：工件不在应在的位置</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Footprint mismatch</source>
        <translation>轮廓不匹配</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Not converged</source>
        <translation>未收敛</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Ambiguous: %1 cannot be determined</source>
        <translation>不唯一：无法确定 %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>a degree of freedom</source>
        <translation>某个自由度</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Not localised</source>
        <translation>未定位</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Capture a depth frame to see the table, then press Localise.</source>
        <translation>采集一帧深度图像以查看台面，然后按“定位”。</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+96"/>
        <source>Load a part first (Part stage).</source>
        <translation>请先加载工件（“工件”步骤）。</translation>
    </message>
    <message>
        <location line="-93"/>
        <source>%1 × %2 pixels, %3 with depth</source>
        <translation>%1 × %2 像素，其中 %3 个有深度</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Depth frame captured</source>
        <translation>已采集深度图像</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Check that the table and the hole the part leaves are visible, then press Localise.</source>
        <translation>确认台面以及工件留下的孔洞可见，然后按“定位”。</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Check the pose and the green boundary on the part, then press Accept.</source>
        <translation>检查位姿以及工件上的绿色边界，然后按“采用位姿”。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Check that the depth camera sees the table (lens clear, table 0.4 to 2 m away) and that the cell file&apos;s table plane is right, then capture again.</source>
        <translation>确认深度相机能看到台面（镜头无遮挡，台面距离 0.4 至 2 m），并且单元文件中的台面平面正确，然后重新采集。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Check that the part lies on the table near its nominal position and in the depth camera&apos;s view, then localise again.</source>
        <translation>确认工件放在台面上、靠近名义位置且在深度相机视野内，然后重新定位。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Check that the loaded part is the one on the table and that nothing touches it, then localise again.</source>
        <translation>确认已加载的工件就是台面上的工件且无物体与其接触，然后重新定位。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Move the part closer to its nominal position (within 50 mm and 20°) and localise again.</source>
        <translation>将工件移近其名义位置（50 mm 与 20° 以内），然后重新定位。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The outline of this part is symmetric. Only if the part itself is symmetric about that axis confirm below and accept; otherwise turn the part until it matches its nominal orientation.</source>
        <translation>该工件的轮廓是对称的。仅当工件本身关于该轴对称时，才在下方确认并采用；否则请转动工件，使其与名义方向一致。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Details: %1</source>
        <translation>详细信息：%1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>n = (%1, %2, %3), d = %4 mm, %5 inliers, RMS %6 mm</source>
        <translation>n = (%1, %2, %3)，d = %4 mm，%5 个内点，RMS %6 mm</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>x %1, y %2, z %3 mm, yaw %4°</source>
        <translation>x %1、y %2、z %3 mm，偏航 %4°</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Δ %1, %2 mm, Δyaw %3°</source>
        <translation>Δ %1、%2 mm，Δ偏航 %3°</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 mm (%2 ICP iterations, %3 s)</source>
        <translation>%1 mm（%2 次 ICP 迭代，%3 s）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>mean %1 mm, std %2 mm, %3 points</source>
        <translation>均值 %1 mm，标准差 %2 mm，%3 个点</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 % of the boundary within 3 mm, hole / footprint area %2</source>
        <translation>%1 % 的边界在 3 mm 以内，孔洞/轮廓面积比 %2</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>No depth camera is configured for this cell.</source>
        <translation>此单元未配置深度相机。</translation>
    </message>
    <message>
        <location line="+12"/>
        <location line="+9"/>
        <source>Localise</source>
        <translation>定位</translation>
    </message>
    <message>
        <location line="-8"/>
        <source>Simulated cell</source>
        <translation>仿真单元</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Seed</source>
        <translation>随机种子</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Place part</source>
        <translation>放置工件</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Put the simulated part at a random offset from its nominal pose (up to 15 mm and 5°), so that the localisation has something to find.</source>
        <translation>将仿真工件放在相对名义位姿随机偏移的位置（最多 15 mm 和 5°），以便定位有偏移可找。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The simulated part lies at its nominal pose.</source>
        <translation>仿真工件位于名义位姿。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Capture</source>
        <translation>采集</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancel (Esc)</source>
        <translation>取消 (Esc)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pose (base)</source>
        <translation>位姿（基座）</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Offset from nominal</source>
        <translation>相对名义位姿的偏移</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>RMS</source>
        <translation>RMS</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Boundary distance</source>
        <translation>边界距离</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit</source>
        <translation>拟合</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+7"/>
        <source>Table plane</source>
        <translation>台面平面</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>Depth frame</source>
        <translation>深度图像</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Shown in the 3D view</source>
        <translation>在三维视图中显示</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Depth cloud (grey: table, amber: objects)</source>
        <translation>深度点云（灰色：台面，琥珀色：物体）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Hole boundary before ICP (orange)</source>
        <translation>ICP 前的孔洞边界（橙色）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Hole boundary after ICP (green)</source>
        <translation>ICP 后的孔洞边界（绿色）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The part is symmetric: accept the ambiguous pose</source>
        <translation>工件是对称的：采用不唯一的位姿</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Accept pose</source>
        <translation>采用位姿</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Use this pose for the scan. Enabled when the verdict is OK (or ambiguous and confirmed for a symmetric part).</source>
        <translation>将此位姿用于扫描。结论为“正常”时可用（或结论不唯一且已确认工件对称时）。</translation>
    </message>
</context>
<context>
    <name>specscan::ui::LogDock</name>
    <message>
        <location filename="../ui/main/log_dock.cpp" line="+66"/>
        <source>Log</source>
        <translation>日志</translation>
    </message>
</context>
<context>
    <name>specscan::ui::LoginDialog</name>
    <message>
        <location filename="../ui/users/login_dialog.cpp" line="+103"/>
        <location line="+8"/>
        <source>Log In</source>
        <translation>登录</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>Log in to SpecScan. Operators run scans and review defects; engineers also edit recipes, plans and the cell.</source>
        <translation>登录 SpecScan。操作员执行扫描并复核缺陷；工程师还可编辑配方、规划和工作站。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;User name:</source>
        <translation>用户名(&amp;U)：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Password:</source>
        <translation>密码(&amp;P)：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Your SpecScan account (letters, digits, dot, underscore, hyphen)</source>
        <translation>您的 SpecScan 账户（字母、数字、点、下划线、连字符）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Five wrong passwords in a row lock the account for a few minutes</source>
        <translation>连续五次输错密码将锁定账户几分钟</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
</context>
<context>
    <name>specscan::ui::MainWindow</name>
    <message>
        <location filename="../ui/main/main_window.cpp" line="+79"/>
        <source>Car &amp;Mirror Housing</source>
        <translation>汽车后视镜壳体(&amp;M)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Computer M&amp;ouse Shell</source>
        <translation>电脑鼠标外壳(&amp;O)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Bottle</source>
        <translation>瓶子(&amp;B)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;YCB Mustard Bottle (scanned)</source>
        <translation>YCB 芥末瓶（扫描）(&amp;Y)</translation>
    </message>
    <message>
        <location line="+82"/>
        <source>Planning %1...</source>
        <translation>正在规划 %1...</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Planning cancelled</source>
        <translation>规划已取消</translation>
    </message>
    <message>
        <location line="+147"/>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Open...</source>
        <translation>打开(&amp;O)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open a mesh or CAD file (%1)</source>
        <translation>打开网格或 CAD 文件（%1）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open &amp;Demo Part</source>
        <translation>打开演示零件(&amp;D)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Open &amp;Recent</source>
        <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Clear Menu</source>
        <translation>清除菜单(&amp;C)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Main Toolbar</source>
        <translation>主工具栏</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reset &amp;Camera</source>
        <translation>重置相机(&amp;C)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show the whole part again</source>
        <translation>重新显示整个零件</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reset &amp;Layout</source>
        <translation>重置布局(&amp;L)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel loading or planning (Esc)</source>
        <translation>取消加载或规划（Esc）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>1 Part</source>
        <translation>1 零件</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>2 Plan</source>
        <translation>2 规划</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>3 Localise</source>
        <translation>3 定位</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>4 Scan</source>
        <translation>4 扫描</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>5 Review</source>
        <translation>5 复核</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Load and check the part (Ctrl+1)</source>
        <translation>加载并检查零件（Ctrl+1）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Plan the scan and preview the path (Ctrl+2)</source>
        <translation>规划扫描并预览路径（Ctrl+2）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Find the part on the table with the depth camera (Ctrl+3)</source>
        <translation>用深度相机在工作台上找到零件（Ctrl+3）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Run the scan (Ctrl+4)</source>
        <translation>执行扫描（Ctrl+4）</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Review the detections (Ctrl+5)</source>
        <translation>复核检测结果（Ctrl+5）</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Workflow</source>
        <translation>工作流程</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Layers</source>
        <translation>图层</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Layers</source>
        <translation>图层(&amp;L)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Regions</source>
        <translation>区域</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Patches</source>
        <translation>扫描片</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Cameras</source>
        <translation>相机</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tour</source>
        <translation>巡回路径</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Coverage</source>
        <translation>覆盖率</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Cell</source>
        <translation>工作站</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Robot</source>
        <translation>机器人</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Unreachable</source>
        <translation>不可达</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Exterior points coloured by region</source>
        <translation>按区域着色的外表面点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Patch outlines with their scan direction</source>
        <translation>扫描片轮廓及其扫描方向</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The line camera at the start of every pass</source>
        <translation>每条扫描道起点处的线扫相机</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The tour through the passes, numbered</source>
        <translation>经过各扫描道的巡回路径（带编号）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Passes covering each point; uncovered points in red</source>
        <translation>覆盖每个点的扫描道数；未覆盖的点为红色</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Table, robot base and depth camera</source>
        <translation>工作台、机器人底座和深度相机</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The arm at the path preview&apos;s pose</source>
        <translation>处于路径预览位姿的机械臂</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Passes the arm cannot follow where the part lies, in red</source>
        <translation>零件所在位置机械臂无法执行的扫描道，红色显示</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Undo</source>
        <translation>撤销(&amp;U)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Redo</source>
        <translation>重做(&amp;R)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Plan</source>
        <translation>规划(&amp;P)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Plan the scan of the loaded part (F5)</source>
        <translation>规划已加载零件的扫描（F5）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Path Preview</source>
        <translation>路径预览</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;About SpecScan</source>
        <translation>关于 SpecScan(&amp;A)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>About &amp;Qt</source>
        <translation>关于 Qt(&amp;Q)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Loading progress</source>
        <translation>加载进度</translation>
    </message>
    <message>
        <location line="+163"/>
        <source>Localisation: %1</source>
        <translation>定位：%1</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>Load a part first (Part stage).</source>
        <translation>请先加载零件（零件步骤）。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Check the parameters: %1</source>
        <translation>请检查参数：%1</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Review the detections, browse the history and the statistics (Ctrl+5)</source>
        <translation>复核检测结果，浏览历史记录和统计（Ctrl+5）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Review (Ctrl+5): no records database is open</source>
        <translation>复核（Ctrl+5）：未打开记录数据库</translation>
    </message>
    <message>
        <location filename="../ui/main/main_window_records.cpp" line="-209"/>
        <source>Recipe saved as version %1 in %2</source>
        <translation>配方已保存为版本 %1，位于 %2</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Review of %1 closed: %2</source>
        <translation>%1 的复核已完成：%2</translation>
    </message>
    <message>
        <location line="+81"/>
        <source>No records database is open: there are no accounts to log in to.</source>
        <translation>未打开记录数据库：没有可登录的账户。</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>open user management</source>
        <translation>打开用户管理</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Users</source>
        <translation>用户</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>not logged in</source>
        <translation>未登录</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Logged in since %1 (UTC)</source>
        <translation>自 %1 (UTC) 起已登录</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>File &gt; Log In</source>
        <translation>文件 &gt; 登录</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Review</source>
        <translation>复核</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>History</source>
        <translation>历史记录</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Statistics</source>
        <translation>统计</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open Reci&amp;pe...</source>
        <translation>打开配方(&amp;P)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open an inspection recipe: plan, camera, detection and verdict settings</source>
        <translation>打开检测配方：规划、相机、检测和判定设置</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Save Recipe</source>
        <translation>保存配方(&amp;S)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save the recipe as a new version (engineers)</source>
        <translation>将配方保存为新版本（工程师）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save Recipe &amp;As...</source>
        <translation>配方另存为(&amp;A)...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Log &amp;In...</source>
        <translation>登录(&amp;L)...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Log &amp;Out</source>
        <translation>注销(&amp;T)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Tools</source>
        <translation>工具(&amp;T)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Users...</source>
        <translation>用户(&amp;U)...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Accounts and roles (admins)</source>
        <translation>账户和角色（管理员）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Settings...</source>
        <translation>设置(&amp;S)...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Language and theme</source>
        <translation>语言和主题</translation>
    </message>
    <message>
        <location filename="../ui/main/main_window.cpp" line="+37"/>
        <location line="+130"/>
        <source>Cancelling...</source>
        <translation>正在取消...</translation>
    </message>
    <message>
        <location line="-101"/>
        <source>Planned %1: %2 regions, %3 patches</source>
        <translation>已规划 %1：%2 个区域，%3 个扫描片</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Planning failed: %1</source>
        <translation>规划失败：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Planning failed</source>
        <translation>规划失败</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>&lt;br&gt;Reachable by the arm</source>
        <translation>&lt;br&gt;机械臂可达</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;br&gt;&lt;span style=&apos;color:#e62828&apos;&gt;Unreachable:&lt;/span&gt; %1</source>
        <translation>&lt;br&gt;&lt;span style=&apos;color:#e62828&apos;&gt;不可达：&lt;/span&gt; %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&lt;b&gt;Patch %1&lt;/b&gt; (region %2, pass %3 of the tour)&lt;br&gt;%4 × %5 mm, depth %6 mm, max. angle %7°&lt;br&gt;%8 points, %9 lines at %10 kHz, ROI %11 px from %12</source>
        <translation>&lt;b&gt;扫描片 %1&lt;/b&gt;（区域 %2，巡回路径第 %3 道）&lt;br&gt;%4 × %5 mm，深度 %6 mm，最大角度 %7°&lt;br&gt;%8 个点，%9 行，%10 kHz，ROI %11 像素，起始 %12</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>&lt;b&gt;&lt;span style=&apos;color:%1&apos;&gt;■&lt;/span&gt; Region %2&lt;/b&gt;&lt;br&gt;%3 points, %4 patches, max. angle to the mean normal %5°&lt;br&gt;mean normal (%6, %7, %8)</source>
        <translation>&lt;b&gt;&lt;span style=&apos;color:%1&apos;&gt;■&lt;/span&gt; 区域 %2&lt;/b&gt;&lt;br&gt;%3 个点，%4 个扫描片，与平均法向的最大角度 %5°&lt;br&gt;平均法向 (%6, %7, %8)</translation>
    </message>
    <message>
        <location line="+68"/>
        <source>Cell: %1</source>
        <translation>单元：%1</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>No part loaded</source>
        <translation>未加载零件</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 — %2 × %3 × %4 mm, %5 triangles</source>
        <translation>%1 — %2 × %3 × %4 mm，%5 个三角形</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>SpecScan</source>
        <translation>SpecScan</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 — SpecScan</source>
        <translation>%1 — SpecScan</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>SpecScan — cell %1</source>
        <translation>SpecScan — 单元 %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 — SpecScan — cell %2</source>
        <translation>%1 — SpecScan — 单元 %2</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Meshes and CAD files (%1)</source>
        <translation>网格和 CAD 文件 (%1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>All files (*)</source>
        <translation>所有文件 (*)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Open Part</source>
        <translation>打开零件</translation>
    </message>
    <message>
        <location line="+15"/>
        <location line="+7"/>
        <source>Loading: %p%</source>
        <translation>加载中：%p%</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>Loading %1...</source>
        <translation>正在加载 %1...</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1: %p%</source>
        <translation>%1：%p%</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Loaded %1</source>
        <translation>已加载 %1</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Could not open %1</source>
        <translation>无法打开 %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Cannot Open Part</source>
        <translation>无法打开零件</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Could not open %1.</source>
        <translation>无法打开 %1。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Loading %1 cancelled</source>
        <translation>已取消加载 %1</translation>
    </message>
</context>
<context>
    <name>specscan::ui::PartInfoDock</name>
    <message>
        <location filename="../ui/main/part_info_dock.cpp" line="+47"/>
        <location line="+10"/>
        <source>Part</source>
        <translation>零件</translation>
    </message>
    <message>
        <location line="-9"/>
        <source>Property</source>
        <translation>属性</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Value</source>
        <translation>值</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>none loaded</source>
        <translation>未加载</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Source</source>
        <translation>来源</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Format</source>
        <translation>格式</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Units</source>
        <translation>单位</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Triangles</source>
        <translation>三角形</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Vertices</source>
        <translation>顶点</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Size</source>
        <translation>尺寸</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 × %2 × %3 mm</source>
        <translation>%1 × %2 × %3 mm</translation>
    </message>
    <message>
        <location line="-9"/>
        <source>%1 (from the file)</source>
        <translation>%1（来自文件）</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 (assumed)</source>
        <translation>%1（假定）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The file does not declare its unit; check the size below.</source>
        <translation>文件未声明单位；请核对下方的尺寸。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Box minimum</source>
        <translation>包围盒最小值</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+1"/>
        <source>(%1, %2, %3) mm</source>
        <translation>(%1, %2, %3) mm</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Box maximum</source>
        <translation>包围盒最大值</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Area</source>
        <translation>面积</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 cm²</source>
        <translation>%1 cm²</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Watertight</source>
        <translation>水密</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>yes</source>
        <translation>是</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>no</source>
        <translation>否</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open boundary edges</source>
        <translation>开放边界边</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Non-manifold edges</source>
        <translation>非流形边</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Inconsistently oriented edges</source>
        <translation>方向不一致的边</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dropped degenerate triangles</source>
        <translation>已删除的退化三角形</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Merged vertices</source>
        <translation>已合并的顶点</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+2"/>
        <source>Import warnings</source>
        <translation>导入警告</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>none</source>
        <translation>无</translation>
    </message>
</context>
<context>
    <name>specscan::ui::PartView</name>
    <message>
        <location filename="../ui/views/part_view.cpp" line="+775"/>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <location line="+108"/>
        <location line="+621"/>
        <source>No part loaded.
Open a mesh or CAD file with File ▸ Open…, pick a demo part, or drop a file here.</source>
        <translation>未加载零件。
请通过“文件 ▸ 打开…”打开网格或 CAD 文件，选择演示零件，或将文件拖放到此处。</translation>
    </message>
    <message>
        <location line="-345"/>
        <source>Regions N&lt;sub&gt;R&lt;/sub&gt; = %1 (γ = %2°)&lt;br&gt;Patches: %3&lt;br&gt;Coverage: %4 %&lt;br&gt;&lt;span style=&apos;color:#f28b82&apos;&gt;■&lt;/span&gt; not covered (coverage layer)</source>
        <translation>区域 N&lt;sub&gt;R&lt;/sub&gt; = %1（γ = %2°）&lt;br&gt;扫描片：%3&lt;br&gt;覆盖率：%4 %&lt;br&gt;&lt;span style=&apos;color:#f28b82&apos;&gt;■&lt;/span&gt; 未覆盖（覆盖率图层）</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&lt;span style=&apos;color:#e62828&apos;&gt;☒&lt;/span&gt; unreachable where the part lies: %1 of %2 passes</source>
        <translation>&lt;span style=&apos;color:#e62828&apos;&gt;☒&lt;/span&gt; 零件所在位置不可达：%2 道中 %1 道</translation>
    </message>
</context>
<context>
    <name>specscan::ui::PathPreview</name>
    <message>
        <location filename="../ui/plan/path_preview.cpp" line="+85"/>
        <source>Previous pose</source>
        <translation>上一个位姿</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Next pose</source>
        <translation>下一个位姿</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+63"/>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <location line="-63"/>
        <location line="+69"/>
        <source>Play</source>
        <translation>播放</translation>
    </message>
    <message>
        <location line="-68"/>
        <source>Scrub through the camera poses of the tour</source>
        <translation>拖动浏览巡回路径中的相机位姿</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Playback speed</source>
        <translation>播放速度</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>%1 of %2 poses cannot be reached by the arm in this cell: the plan cannot be executed as it is.</source>
        <translation>%2 个位姿中有 %1 个在此工作站中机械臂无法到达：该规划无法按原样执行。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>All %1 poses are reachable (inverse kinematics within the joint limits).</source>
        <translation>全部 %1 个位姿均可到达（逆运动学解在关节限位内）。</translation>
    </message>
    <message>
        <location line="+61"/>
        <source>Plan the part to preview the robot&apos;s path.</source>
        <translation>规划零件后即可预览机器人路径。</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Pose %1 of %2: pass %3 of %4 (patch %5), %6</source>
        <translation>位姿 %1/%2：扫描道 %3/%4（扫描片 %5），%6</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>last line</source>
        <translation>最后一行</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>first line</source>
        <translation>第一行</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Unreachable: %1</source>
        <translation>无法到达：%1</translation>
    </message>
</context>
<context>
    <name>specscan::ui::PlanDock</name>
    <message>
        <location filename="../ui/plan/plan_dock.cpp" line="+181"/>
        <location line="+36"/>
        <source>Plan</source>
        <translation>规划</translation>
    </message>
    <message>
        <location line="-35"/>
        <source>Region similarity γ:</source>
        <translation>区域相似度 γ：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Patch similarity β:</source>
        <translation>扫描片相似度 β：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Samples N&lt;sub&gt;M&lt;/sub&gt;:</source>
        <translation>采样点 N&lt;sub&gt;M&lt;/sub&gt;：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Seed:</source>
        <translation>随机种子：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Segmentation:</source>
        <translation>分割：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Focal length f:</source>
        <translation>焦距 f：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>f-number:</source>
        <translation>光圈数：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Working distance w:</source>
        <translation>工作距离 w：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scan speed v:</source>
        <translation>扫描速度 v：</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Largest angle between a point&apos;s normal and its region&apos;s mean normal (paper eq. 5), 1–89°.</source>
        <translation>点法向与其区域平均法向之间的最大夹角（论文式 5），1–89°。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Largest angle between a point&apos;s normal and its patch&apos;s camera axis (paper eq. 7), 1–89°.</source>
        <translation>点法向与其扫描片相机光轴之间的最大夹角（论文式 7），1–89°。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Points sampled on the surface; 0 = automatic (about six across the widest in-focus pass), up to 2,000,000.</source>
        <translation>在表面上采样的点数；0 = 自动（在最宽的清晰扫描道上约六个点），最多 2,000,000。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Seed of the sampling and the segmentation: the same seed gives the same plan.</source>
        <translation>采样和分割的随机种子：相同的种子得到相同的规划。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fast: same guarantee as the paper&apos;s Algorithm 1 with far fewer passes. Paper: Algorithm 1 as written.</source>
        <translation>快速：与论文算法 1 保证相同，但迭代次数少得多。论文：按原文实现的算法 1。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Lens focal length in mm (Cinegon 1.8/16: 16 mm).</source>
        <translation>镜头焦距，单位 mm（Cinegon 1.8/16：16 mm）。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Aperture f-number; larger gives more depth of view V&lt;sub&gt;D&lt;/sub&gt; (Cinegon: f/1.8 to f/16).</source>
        <translation>光圈数；越大景深 V&lt;sub&gt;D&lt;/sub&gt; 越大（Cinegon：f/1.8 至 f/16）。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Distance from the camera to the surface along the optical axis, in mm.</source>
        <translation>沿光轴从相机到表面的距离，单位 mm。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Travel speed of the camera during a pass, in mm/s; sets the line rate (eq. 17).</source>
        <translation>扫描道中相机的移动速度，单位 mm/s；决定行频（式 17）。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <location line="+0"/>
        <source> mm/s</source>
        <translation> mm/s</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Automatic</source>
        <translation>自动</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fast</source>
        <translation>快速</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Paper (Algorithm 1)</source>
        <translation>论文（算法 1）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Plan the scan of the loaded part (F5)</source>
        <translation>规划已加载零件的扫描（F5）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel planning (Esc)</source>
        <translation>取消规划（Esc）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Quantity</source>
        <translation>项目</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Value</source>
        <translation>数值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>N_M: sampled points</source>
        <translation>N_M：采样点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>N_E: exterior points</source>
        <translation>N_E：外表面点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>N_R: regions</source>
        <translation>N_R：区域</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Patches (passes)</source>
        <translation>扫描片（扫描道）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Coverage</source>
        <translation>覆盖率</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Path length</source>
        <translation>路径长度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scan time</source>
        <translation>扫描时间</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reachable passes</source>
        <translation>可达扫描道</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sampling</source>
        <translation>采样</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Exterior filter</source>
        <translation>外表面筛选</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Normals</source>
        <translation>法向</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Segmentation</source>
        <translation>分割</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Patch planning</source>
        <translation>扫描片规划</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tour</source>
        <translation>巡回路径</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Coverage check</source>
        <translation>覆盖率检查</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Planning time</source>
        <translation>规划时间</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Parameters changed since this plan was made: plan again before scanning.</source>
        <translation>此规划生成后参数已更改：扫描前请重新规划。</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+146"/>
        <source>Click a patch or a region point in the 3D view to see its numbers.</source>
        <translation>在三维视图中点击扫描片或区域点以查看其数据。</translation>
    </message>
    <message>
        <location line="-124"/>
        <source>Change %1</source>
        <translation>更改 %1</translation>
    </message>
    <message>
        <location line="+61"/>
        <source>Field of view V&lt;sub&gt;F&lt;/sub&gt; = %1 mm, depth of view V&lt;sub&gt;D&lt;/sub&gt; = %2 mm, pixel footprint %3 µm</source>
        <translation>视场 V&lt;sub&gt;F&lt;/sub&gt; = %1 mm，景深 V&lt;sub&gt;D&lt;/sub&gt; = %2 mm，像素足迹 %3 µm</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Line rate %1 kHz of at most %2 kHz%3</source>
        <translation>行频 %1 kHz（最高 %2 kHz）%3</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> — too fast for the camera: lower the speed</source>
        <translation> — 超出相机能力：请降低速度</translation>
    </message>
    <message>
        <location line="+15"/>
        <location line="+6"/>
        <source>Planning: %p%</source>
        <translation>规划：%p%</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1: %p%</source>
        <translation>%1：%p%</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not checked</source>
        <translation>未检查</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 of %2 (%3 %)</source>
        <translation>%2 中 %1（%3 %）</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 min</source>
        <translation>%1 分钟</translation>
    </message>
</context>
<context>
    <name>specscan::ui::RecipeActions</name>
    <message>
        <location filename="../ui/users/recipe_actions.cpp" line="+44"/>
        <source>SpecScan recipes (*.json);;All files (*)</source>
        <translation>SpecScan 配方 (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Recipe Warning</source>
        <translation>配方警告</translation>
    </message>
    <message>
        <location line="+82"/>
        <source>%1 = %2 is outside the Plan panel&apos;s range; the panel shows %3 and a save writes that.</source>
        <translation>%1 = %2 超出“规划”面板的范围；面板显示 %3，保存时将写入该值。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>open recipe %1</source>
        <translation>打开配方 %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Opening the recipe was refused: %1</source>
        <translation>打开配方被拒绝：%1</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+9"/>
        <location line="+116"/>
        <source>Open Recipe</source>
        <translation>打开配方</translation>
    </message>
    <message>
        <location line="-120"/>
        <source>%1 The recipe in use is unchanged.

%2</source>
        <translation>%1 当前使用的配方保持不变。

%2</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>The recipe&apos;s CAD %1 cannot be checked: %2</source>
        <translation>无法检查配方的 CAD %1：%2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The CAD %1 changed since the recipe was saved (SHA-256 differs); check the plan before scanning.</source>
        <translation>自配方保存以来，CAD %1 已更改（SHA-256 不同）；扫描前请检查规划。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Recipe Warnings</source>
        <translation>配方警告</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>A recipe save is still running.</source>
        <translation>配方保存仍在进行中。</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+84"/>
        <source>save recipe %1</source>
        <translation>保存配方 %1</translation>
    </message>
    <message>
        <location line="-81"/>
        <location line="+84"/>
        <source>Saving the recipe was refused; nothing was written.

%1</source>
        <translation>保存配方被拒绝；未写入任何内容。

%1</translation>
    </message>
    <message>
        <location line="-82"/>
        <location line="+6"/>
        <location line="+31"/>
        <location line="+17"/>
        <location line="+30"/>
        <source>Save Recipe</source>
        <translation>保存配方</translation>
    </message>
    <message>
        <location line="-80"/>
        <location line="+30"/>
        <source>The recipe was not saved: %1</source>
        <translation>配方未保存：%1</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>The recipe was saved, but the audit log could not be written: %1</source>
        <translation>配方已保存，但无法写入审计日志：%1</translation>
    </message>
    <message>
        <location line="+39"/>
        <location line="+8"/>
        <source>Save Recipe As</source>
        <translation>配方另存为</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>Part number (the product id runs are filed under):</source>
        <translation>零件号（运行记录归档所依据的产品编号）：</translation>
    </message>
</context>
<context>
    <name>specscan::ui::ReportWriter</name>
    <message>
        <location filename="../ui/reports/report_writer.cpp" line="+91"/>
        <source>Inspection report</source>
        <translation>检测报告</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Serial number</source>
        <translation>序列号</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Lot</source>
        <translation>批次</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Part number</source>
        <translation>零件号</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Result id</source>
        <translation>结果编号</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Job</source>
        <translation>任务</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Operator</source>
        <translation>操作员</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Recipe</source>
        <translation>配方</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1, version %2</source>
        <translation>%1，版本 %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Recipe hash (SHA-256)</source>
        <translation>配方哈希 (SHA-256)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Plan hash</source>
        <translation>规划哈希</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scanned with software</source>
        <translation>扫描所用软件</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Report written by software</source>
        <translation>报告生成软件</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Started (UTC)</source>
        <translation>开始时间 (UTC)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ended (UTC)</source>
        <translation>结束时间 (UTC)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cycle time</source>
        <translation>节拍时间</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>State</source>
        <translation>状态</translation>
    </message>
    <message>
        <location line="+0"/>
        <source> (partial)</source>
        <translation>（不完整）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> (simulated cell)</source>
        <translation>（仿真工作站）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Patches</source>
        <translation>扫描块</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 of %2 scanned</source>
        <translation>已扫描 %1 / %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Automatic verdict</source>
        <translation>自动判定</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+4"/>
        <source>Reviewed verdict</source>
        <translation>复核判定</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>%1 (by %2, %3 UTC)</source>
        <translation>%1（%2，%3 UTC）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>not reviewed</source>
        <translation>未复核</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Devices</source>
        <translation>设备</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No device serials were recorded.</source>
        <translation>未记录设备序列号。</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Part</source>
        <translation>零件</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Defects (%1)</source>
        <translation>缺陷（%1）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No defects were found.</source>
        <translation>未发现缺陷。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No.</source>
        <translation>序号</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Crop</source>
        <translation>局部图</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Defect</source>
        <translation>缺陷</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Automatic</source>
        <translation>自动</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Decision</source>
        <translation>决定</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Reviewers</source>
        <translation>复核人</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>no image</source>
        <translation>无图像</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>image not available</source>
        <translation>图像不可用</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1, %2, %3</source>
        <translation>%1，%2，%3</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>open</source>
        <translation>待定</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>%1: %2&lt;br&gt;%3 UTC</source>
        <translation>%1：%2&lt;br&gt;%3 UTC</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1, %2 mm, score %3&lt;br&gt;patch %4, position %5 mm</source>
        <translation>%1，%2 毫米，评分 %3&lt;br&gt;扫描块 %4，位置 %5 毫米</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>%1 further defects are not listed.</source>
        <translation>另有 %1 个缺陷未列出。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Written %1 UTC by %2.</source>
        <translation>由 %2 于 %1 UTC 生成。</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Inspection report %1</source>
        <translation>检测报告 %1</translation>
    </message>
</context>
<context>
    <name>specscan::ui::ReviewJob</name>
    <message>
        <location filename="../ui/review/review_job.cpp" line="+168"/>
        <source>No records database is open.</source>
        <translation>未打开记录数据库。</translation>
    </message>
    <message>
        <location line="+41"/>
        <location line="+32"/>
        <source>No run is open for review.</source>
        <translation>没有打开待复核的运行。</translation>
    </message>
    <message>
        <location line="-29"/>
        <source>Log in to record review decisions (the review records who decided).</source>
        <translation>请登录以记录复核决定（复核会记录由谁做出决定）。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Defect %1 is not listed in this review.</source>
        <translation>缺陷 %1 不在本次复核列表中。</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Log in to close the review (the review records who closed it).</source>
        <translation>请登录以完成复核（复核会记录由谁完成）。</translation>
    </message>
</context>
<context>
    <name>specscan::ui::ReviewPage</name>
    <message>
        <location filename="../ui/review/review_page.cpp" line="+30"/>
        <source>Scratch</source>
        <translation>划痕</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dent</source>
        <translation>凹坑</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dust</source>
        <translation>灰尘</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reflection</source>
        <translation>反光</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Edge</source>
        <translation>边缘</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Other</source>
        <translation>其他</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Accepted (real defect)</source>
        <translation>已接受（真实缺陷）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Rejected (false alarm)</source>
        <translation>已拒绝（误报）</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+32"/>
        <source>Unsure</source>
        <translation>不确定</translation>
    </message>
    <message>
        <location line="-24"/>
        <source>PASS</source>
        <translation>合格</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>FAIL</source>
        <translation>不合格</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>undecided</source>
        <translation>未判定</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>scratch</source>
        <translation>划痕</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>pit</source>
        <translation>凹坑</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>dust</source>
        <translation>灰尘</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>other</source>
        <translation>其他</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Accepted</source>
        <translation>已接受</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rejected</source>
        <translation>已拒绝</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open</source>
        <translation>待定</translation>
    </message>
    <message>
        <location line="+55"/>
        <source>%1  %2 mm  %3</source>
        <translation>%1  %2 mm  %3</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Defect %1, patch %2: %3, %4 mm, score %5 (severity %6)</source>
        <translation>缺陷 %1，扫描块 %2：%3，%4 mm，评分 %5（严重度 %6）</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>image not available</source>
        <translation>图像不可用</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>loading…</source>
        <translation>正在加载…</translation>
    </message>
    <message>
        <location line="+192"/>
        <source>The run could not be opened for review.</source>
        <translation>无法打开该运行进行复核。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The run could not be opened for review: %1</source>
        <translation>无法打开该运行进行复核：%1</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The decision was not stored: %1</source>
        <translation>决定未保存：%1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Review closed: the part verdict %1 is stored.</source>
        <translation>复核已完成：零件判定 %1 已保存。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The review was not closed: %1</source>
        <translation>复核未完成：%1</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>image not available
%1</source>
        <translation>图像不可用
%1</translation>
    </message>
    <message>
        <location line="+17"/>
        <location line="+41"/>
        <source>Open a finished run to review its defects.</source>
        <translation>打开一个已完成的运行以复核其缺陷。</translation>
    </message>
    <message>
        <location line="-35"/>
        <source>&amp;Accept (A)</source>
        <translation>接受(&amp;A)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A real defect</source>
        <translation>真实缺陷</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Reject (R)</source>
        <translation>拒绝(&amp;R)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A false alarm; needs a reason</source>
        <translation>误报；需要填写原因</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Unsure (U)</source>
        <translation>不确定(&amp;U)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ask someone else; does not complete the review</source>
        <translation>请他人判断；不会完成复核</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reason:</source>
        <translation>原因：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Comment:</source>
        <translation>备注：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Optional comment (Enter to edit, Enter again to return)</source>
        <translation>可选备注（按 Enter 编辑，再按 Enter 返回）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>(no reason)</source>
        <translation>（无原因）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Decisions on this defect:</source>
        <translation>对此缺陷的决定：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time</source>
        <translation>时间</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>User</source>
        <translation>用户</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Decision</source>
        <translation>决定</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Reason</source>
        <translation>原因</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Comment</source>
        <translation>备注</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Close review</source>
        <translation>完成复核</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Keys: A accept, R reject, U unsure, N / P or arrows next / previous, Home / End, O overlay, F fit, +/- zoom, Enter comment</source>
        <translation>按键：A 接受，R 拒绝，U 不确定，N / P 或方向键 下一个 / 上一个，Home / End，O 叠加显示，F 适应窗口，+/- 缩放，Enter 备注</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Opening run %1…</source>
        <translation>正在打开运行 %1…</translation>
    </message>
    <message>
        <location line="+92"/>
        <source>image not available
the defect has no stored image</source>
        <translation>图像不可用
该缺陷没有存储图像</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Loading image…</source>
        <translation>正在加载图像…</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>No run open for review.</source>
        <translation>没有打开待复核的运行。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Run %1 — serial %2, part %3, %4</source>
        <translation>运行 %1 — 序列号 %2，零件 %3，%4</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>(none)</source>
        <translation>（无）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 of %2 decided (%3 accepted, %4 rejected, %5 unsure, %6 open)</source>
        <translation>已决定 %1 / %2（%3 个已接受，%4 个已拒绝，%5 个不确定，%6 个待定）</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Part verdict: %1</source>
        <translation>零件判定：%1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> (reviewed %1 by %2)</source>
        <translation>（%2 于 %1 复核）</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>This run has no flagged defects to review.</source>
        <translation>此运行没有需要复核的标记缺陷。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>at x %1, y %2, z %3 mm on the part</source>
        <translation>位于零件上 x %1、y %2、z %3 mm 处</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>position on the part not mapped</source>
        <translation>未映射到零件上的位置</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Defect %1 of %2 (id %3, patch %4): %5, %6 mm, score %7, %8. Decision: %9</source>
        <translation>缺陷 %1 / %2（编号 %3，扫描块 %4）：%5，%6 mm，评分 %7，%8。决定：%9</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>open</source>
        <translation>待定</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>No run is open for review.</source>
        <translation>没有打开待复核的运行。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>This run is open read-only: decisions cannot be changed here.</source>
        <translation>此运行以只读方式打开：无法在此更改决定。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No user is logged in: log in to record review decisions.</source>
        <translation>没有用户登录：请登录以记录复核决定。</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Still storing the previous decision; press the key again in a moment.</source>
        <translation>仍在保存上一个决定；请稍后再按一次该键。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>A rejection (false alarm) needs a reason: choose one in the list, then press R again.</source>
        <translation>拒绝（误报）需要原因：请在列表中选择一个原因，然后再按 R。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Storing…</source>
        <translation>正在保存…</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Stored: %1.</source>
        <translation>已保存：%1。</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Every defect needs a decision (accept or reject) before the review can be closed.</source>
        <translation>每个缺陷都需要做出决定（接受或拒绝）后才能完成复核。</translation>
    </message>
</context>
<context>
    <name>specscan::ui::ScanDock</name>
    <message>
        <location filename="../ui/scan/scan_dock.cpp" line="+45"/>
        <source>Idle</source>
        <translation>空闲</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+510"/>
        <source>Preflight</source>
        <translation>预检</translation>
    </message>
    <message>
        <location line="-508"/>
        <source>Localising</source>
        <translation>正在定位</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Scanning</source>
        <translation>正在扫描</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Paused</source>
        <translation>已暂停</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reconnecting</source>
        <translation>正在重新连接</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Finishing</source>
        <translation>正在收尾</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Completed</source>
        <translation>已完成</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Aborted</source>
        <translation>已中止</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <location line="+140"/>
        <source>The scan could not start</source>
        <translation>扫描无法开始</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fix the failed preflight items (see the list and what to do), then press Scan again.</source>
        <translation>修复未通过的预检项（见列表及处理方法），然后再次按“扫描”。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Cannot resume yet</source>
        <translation>暂时无法继续</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Clear the stop in the Devices dock (Unlock), then press Resume.</source>
        <translation>在“设备”面板中解除停止（解锁），然后按“继续”。</translation>
    </message>
    <message>
        <location line="+70"/>
        <source>Load a part first (Part stage).</source>
        <translation>请先加载工件（“工件”步骤）。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Plan the part first (Plan stage).</source>
        <translation>请先规划工件（“规划”步骤）。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The plan is out of date: plan again (Plan stage).</source>
        <translation>规划已过期：请重新规划（“规划”步骤）。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Localise the part and accept its pose first (Localise stage).</source>
        <translation>请先定位工件并采用其位姿（“定位”步骤）。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No robot is configured for this cell.</source>
        <translation>此单元未配置机器人。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No line camera is configured.</source>
        <translation>未配置线扫相机。</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Enter the part&apos;s serial number</source>
        <translation>输入零件的序列号</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Every record is filed under the serial number of the part on the table.</source>
        <translation>每条记录都以台面上零件的序列号归档。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>start a scan of %1</source>
        <translation>启动对 %1 的扫描</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Scan refused</source>
        <translation>扫描被拒绝</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>The scan settings are not valid</source>
        <translation>扫描设置无效</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>%v of %m patches</source>
        <translation>%v / %m 个扫描块</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>OK</source>
        <translation>通过</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>What to do: %1</source>
        <translation>处理方法：%1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Preflight: all %1 checks passed</source>
        <translation>预检：全部 %1 项通过</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Preflight: %1 of %2 checks failed</source>
        <translation>预检：%2 项中有 %1 项未通过</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 of %2 patches</source>
        <translation>%1 / %2 个扫描块</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: patch %2 of %3</source>
        <translation>%1：第 %2 / %3 个扫描块</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Elapsed %1, remaining about %2, %3 s per patch</source>
        <translation>已用 %1，剩余约 %2，每个扫描块 %3 s</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Protective stop</source>
        <translation>保护性停止</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The run is paused. Make the cell safe, clear the stop in the Devices dock (Unlock), then press Resume. The interrupted patch is scanned again.</source>
        <translation>运行已暂停。确保单元安全，在“设备”面板中解除停止（解锁），然后按“继续”。被中断的扫描块将重新扫描。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Device lost</source>
        <translation>设备丢失</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The run tries to reconnect. Check the device&apos;s cable and power; press Resume when it is back, or Abort to end the run (the record is kept as partial).</source>
        <translation>运行正在尝试重新连接。检查设备的线缆和电源；设备恢复后按“继续”，或按“中止”结束运行（记录作为不完整记录保留）。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Stopped by the operator</source>
        <translation>已由操作员停止</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Motion is halted and the run is paused. Press Resume to scan the interrupted patch again, or Abort to end the run.</source>
        <translation>运动已停止，运行已暂停。按“继续”重新扫描被中断的扫描块，或按“中止”结束运行。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Patch failed</source>
        <translation>扫描块失败</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The patch stays without results and the record becomes partial. Check the line camera and the light; the run goes on with the next patch.</source>
        <translation>该扫描块没有结果，记录将不完整。检查线扫相机和光源；运行将继续下一个扫描块。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Error</source>
        <translation>错误</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fix the cause named above and start a new scan.</source>
        <translation>排除上述原因后开始新的扫描。</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>&lt;b&gt;%1&lt;/b&gt;: verdict %2, %3 of %4 patches done (%5 failed), %6 defects, %7 s&lt;br&gt;Record %8 in %9</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;：结论 %2，已完成 %4 个扫描块中的 %3 个（%5 个失败），%6 个缺陷，%7 s&lt;br&gt;记录 %8 位于 %9</translation>
    </message>
    <message>
        <location line="+42"/>
        <location line="+15"/>
        <source>Scan</source>
        <translation>扫描</translation>
    </message>
    <message>
        <location line="-14"/>
        <source>Run</source>
        <translation>运行</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Passes to scan</source>
        <translation>扫描道次数</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Serial number</source>
        <translation>序列号</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Lot</source>
        <translation>批次</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Random defects</source>
        <translation>随机缺陷</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Seed</source>
        <translation>随机种子</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Records</source>
        <translation>记录</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>SIM-&lt;time&gt; if empty</source>
        <translation>留空则为 SIM-&lt;时间&gt;</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>required</source>
        <translation>必填</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The serial number of the part on the table; the record is filed under it.</source>
        <translation>台面上零件的序列号；记录以此归档。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The production lot of the part (optional).</source>
        <translation>零件的生产批次（可选）。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>All</source>
        <translation>全部</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scan only the first passes of the tour (a partial record). 0 scans all of them.</source>
        <translation>只扫描路径中的前若干道次（不完整记录）。0 表示全部扫描。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Simulated cell: defects placed at random on the simulated part.</source>
        <translation>仿真单元：在仿真工件上随机放置的缺陷。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pause after the current patch.</source>
        <translation>在当前扫描块完成后暂停。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Resume</source>
        <translation>继续</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop (not an emergency stop)</source>
        <translation>停止（非急停）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Halts the robot&apos;s motion and pauses the run. For danger use the emergency stop button of the cell.</source>
        <translation>停止机器人运动并暂停运行。遇到危险时请使用单元的急停按钮。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Abort</source>
        <translation>中止</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>End the run; the record is closed as aborted (partial).</source>
        <translation>结束运行；记录以“已中止”（不完整）关闭。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Check</source>
        <translation>检查项</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Progress</source>
        <translation>进度</translation>
    </message>
</context>
<context>
    <name>specscan::ui::SettingsDialog</name>
    <message>
        <location filename="../ui/users/settings_dialog.cpp" line="+121"/>
        <source>Settings</source>
        <translation>设置</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Language:</source>
        <translation>语言(&amp;L)：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Theme:</source>
        <translation>主题(&amp;T)：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>System (%1)</source>
        <translation>系统（%1）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The language of menus, panels and messages; applies at once</source>
        <translation>菜单、面板和消息的语言；立即生效</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Light</source>
        <translation>浅色</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dark</source>
        <translation>深色</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dark suits a dim cell. Both themes keep colour for abnormal states only.</source>
        <translation>深色适合光线较暗的工作站。两种主题都只对异常状态使用颜色。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Both settings apply at once and are kept for the next start. The --lang option overrides the language for one run.</source>
        <translation>两项设置均立即生效，并保留到下次启动。--lang 选项可在单次运行中覆盖语言设置。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Close</source>
        <translation>关闭</translation>
    </message>
</context>
<context>
    <name>specscan::ui::StatisticsPage</name>
    <message>
        <location filename="../ui/history/statistics_page.cpp" line="+103"/>
        <source>Scratch</source>
        <translation>划痕</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pit / dent</source>
        <translation>凹坑</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dust</source>
        <translation>灰尘</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Other</source>
        <translation>其他</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Patch %1</source>
        <translation>扫描块 %1</translation>
    </message>
    <message>
        <location line="+256"/>
        <source>No records database is open.</source>
        <translation>未打开记录数据库。</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>The statistics could not be computed: %1 (%2)</source>
        <translation>无法计算统计：%1（%2）</translation>
    </message>
    <message>
        <location line="+46"/>
        <source>%1 (the %2 largest of %3)</source>
        <translation>%1（%3 项中最大的 %2 项）</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+24"/>
        <location line="+146"/>
        <source>Defects</source>
        <translation>缺陷</translation>
    </message>
    <message>
        <location line="-167"/>
        <source>Cumulative %</source>
        <translation>累计 %</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>no defects</source>
        <translation>无缺陷</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Cumulative share</source>
        <translation>累计占比</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Cycle time of the completed runs</source>
        <translation>已完成运行的节拍时间</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>%1–%2 s</source>
        <translation>%1–%2 秒</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+16"/>
        <location line="+91"/>
        <source>Runs</source>
        <translation>运行次数</translation>
    </message>
    <message>
        <location line="-95"/>
        <source>no completed runs</source>
        <translation>无已完成的运行</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cycle time</source>
        <translation>节拍时间</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Yield per week</source>
        <translation>每周良率</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Yield per day</source>
        <translation>每日良率</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Yield %</source>
        <translation>良率 %</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 (%2)</source>
        <translation>%1（%2）</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>no runs</source>
        <translation>无运行</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Week from (inspected parts)</source>
        <translation>周起始日（已检测零件数）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Day (inspected parts)</source>
        <translation>日期（已检测零件数）</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+58"/>
        <source>Yield</source>
        <translation>良率</translation>
    </message>
    <message>
        <location line="-45"/>
        <source>–</source>
        <translation>–</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+2"/>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+2"/>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 passed, %2 failed</source>
        <translation>%1 个合格，%2 个不合格</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 of %2 reviewed defects rejected</source>
        <translation>已复核的 %2 个缺陷中有 %1 个被拒绝</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Defects by class (Pareto)</source>
        <translation>按类别统计缺陷（帕累托）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Defects by region (Pareto)</source>
        <translation>按区域统计缺陷（帕累托）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No runs in this selection.</source>
        <translation>此选择范围内没有运行。</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n run(s) selected; false alarms (rejected in review) are not counted as defects.</source>
        <translation>
            <numerusform>已选择 %n 次运行；误报（复核中被拒绝的）不计为缺陷。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+8"/>
        <source>From</source>
        <translation>从</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>To</source>
        <translation>至</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Last 24 h</source>
        <translation>最近 24 小时</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Last 7 days</source>
        <translation>最近 7 天</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Last 30 days</source>
        <translation>最近 30 天</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Serial</source>
        <translation>序列号(&amp;S)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Lot</source>
        <translation>批次(&amp;L)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Part number</source>
        <translation>零件号(&amp;P)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Recipe</source>
        <translation>配方(&amp;R)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>any</source>
        <translation>任意</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Refresh</source>
        <translation>刷新</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Inspected</source>
        <translation>已检测</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>False-alarm rate</source>
        <translation>误报率</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cycle time (mean)</source>
        <translation>节拍时间（平均值）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cycle time (P95)</source>
        <translation>节拍时间（P95）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Completed runs with a pass or fail verdict</source>
        <translation>具有合格或不合格判定的已完成运行</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rejected / reviewed defects (unsure decisions are not counted)</source>
        <translation>已拒绝 / 已复核的缺陷（不计“不确定”决定）</translation>
    </message>
</context>
<context>
    <name>specscan::ui::UsersDialog</name>
    <message>
        <location filename="../ui/users/users_dialog.cpp" line="+49"/>
        <source>&amp;User name:</source>
        <translation>用户名(&amp;U)：</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Role:</source>
        <translation>角色(&amp;R)：</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>User:</source>
        <translation>用户：</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Password:</source>
        <translation>密码(&amp;P)：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>R&amp;epeat password:</source>
        <translation>重复密码(&amp;E)：</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>The two passwords differ.</source>
        <translation>两次输入的密码不一致。</translation>
    </message>
    <message>
        <location line="+60"/>
        <location line="+93"/>
        <source>Refused: %1</source>
        <translation>被拒绝：%1</translation>
    </message>
    <message>
        <location line="-62"/>
        <source>Cannot read the accounts: %1</source>
        <translation>无法读取账户：%1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>yes</source>
        <translation>是</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+1"/>
        <source>no</source>
        <translation>否</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>until %1</source>
        <translation>至 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>never</source>
        <translation>从未</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>&amp;Deactivate</source>
        <translation>停用(&amp;D)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>&amp;Activate</source>
        <translation>启用(&amp;A)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Only an admin can change accounts. You can see the list.</source>
        <translation>只有管理员才能更改账户。您可以查看列表。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Accounts of this cell. Every change is written to the audit log with the old and the new value.</source>
        <translation>此工作站的账户。每次更改都会连同旧值和新值写入审计日志。</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Another account change is still running.</source>
        <translation>另一项账户更改仍在进行中。</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>create user %1</source>
        <translation>创建用户 %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Created %1 (%2).</source>
        <translation>已创建 %1（%2）。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>change the role of %1</source>
        <translation>更改 %1 的角色</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 is now %2.</source>
        <translation>%1 现在是%2。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>unlock %1</source>
        <translation>解锁 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 is unlocked.</source>
        <translation>%1 已解锁。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>activate %1</source>
        <translation>启用 %1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>deactivate %1</source>
        <translation>停用 %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 is active.</source>
        <translation>%1 已启用。</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 is deactivated.</source>
        <translation>%1 已停用。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>set the password of %1</source>
        <translation>设置 %1 的密码</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The password of %1 is set.</source>
        <translation>%1 的密码已设置。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>New User</source>
        <translation>新建用户</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Change Role</source>
        <translation>更改角色</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Role of %1:</source>
        <translation>%1 的角色：</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Set Password</source>
        <translation>设置密码</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Users</source>
        <translation>用户</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>User</source>
        <translation>用户</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Role</source>
        <translation>角色</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Active</source>
        <translation>已启用</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Locked</source>
        <translation>已锁定</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Last login</source>
        <translation>上次登录</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;New User...</source>
        <translation>新建用户(&amp;N)...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Create an account with a role and an initial password</source>
        <translation>创建一个带角色和初始密码的账户</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Change &amp;Role...</source>
        <translation>更改角色(&amp;R)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Operator: scans and reviews; engineer: also recipes, plans, cell and devices; admin: also users</source>
        <translation>操作员：扫描和复核；工程师：另可管理配方、规划、工作站和设备；管理员：另可管理用户</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Unlock</source>
        <translation>解锁(&amp;U)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Unlock an account locked after too many wrong passwords</source>
        <translation>解锁因密码错误次数过多而被锁定的账户</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A deactivated account cannot log in; its records stay</source>
        <translation>已停用的账户无法登录；其记录会保留</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Set &amp;Password...</source>
        <translation>设置密码(&amp;P)...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Set a new password for the selected account</source>
        <translation>为所选账户设置新密码</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Close</source>
        <translation>关闭</translation>
    </message>
</context>
</TS>
