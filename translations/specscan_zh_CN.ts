<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>main</name>
    <message>
        <location filename="../app/gui/specscan_main.cpp" line="+71"/>
        <source>SpecScan: robotic line-scan inspection of glossy free-form parts.</source>
        <translation>SpecScan：光泽自由曲面零件的机器人线扫描检测。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Mesh or CAD file to open, or a demo part (demo:mirror, demo:mouse, demo:bottle, demo:ycb-bottle).</source>
        <translation>要打开的网格或 CAD 文件，或演示零件（demo:mirror、demo:mouse、demo:bottle、demo:ycb-bottle）。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>[mesh]</source>
        <translation>[网格]</translation>
    </message>
    <message>
        <location line="+2"/>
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
        <location line="+1"/>
        <source>file</source>
        <translation>文件</translation>
    </message>
    <message>
        <location line="+15"/>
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
</context>
<context>
    <name>specscan::ui::AboutDialog</name>
    <message>
        <location filename="../ui/main/about_dialog.cpp" line="+23"/>
        <source>About SpecScan</source>
        <translation>关于 SpecScan</translation>
    </message>
    <message>
        <location line="+15"/>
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
        <location line="+1"/>
        <source>Copyright 2026 the SpecScan developers. Proprietary software, all rights reserved (see LICENSE); the libraries above keep their own licenses.</source>
        <translation>版权所有 2026 SpecScan 开发者。专有软件，保留所有权利（见 LICENSE）；上述程序库保留各自的许可证。</translation>
    </message>
    <message>
        <location line="+2"/>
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
        <location line="+2"/>
        <source>The file contains no usable geometry.</source>
        <translation>文件不包含可用的几何数据。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The part is larger than the configured limit.</source>
        <translation>零件超出了设定的上限。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancelled.</source>
        <translation>已取消。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reading or writing failed at the system level.</source>
        <translation>系统级读写失败。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A device reported a fault.</source>
        <translation>设备报告了故障。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The operation timed out.</source>
        <translation>操作超时。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>An internal error occurred.</source>
        <translation>发生内部错误。</translation>
    </message>
</context>
<context>
    <name>specscan::ui::LogDock</name>
    <message>
        <location filename="../ui/main/log_dock.cpp" line="+57"/>
        <source>Log</source>
        <translation>日志</translation>
    </message>
</context>
<context>
    <name>specscan::ui::MainWindow</name>
    <message>
        <location filename="../ui/main/main_window.cpp" line="+57"/>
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
        <location line="+177"/>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Open...</source>
        <translation>打开(&amp;O)...</translation>
    </message>
    <message>
        <location line="+1"/>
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
        <source>Cancel loading (Esc)</source>
        <translation>取消加载（Esc）</translation>
    </message>
    <message>
        <location line="+1"/>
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
        <location line="+68"/>
        <source>Cancelling...</source>
        <translation>正在取消...</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Cell: %1</source>
        <translation>单元：%1</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>No part loaded</source>
        <translation>未加载零件</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 — %2 × %3 × %4 mm, %5 triangles</source>
        <translation>%1 — %2 × %3 × %4 mm，%5 个三角形</translation>
    </message>
    <message>
        <location line="+13"/>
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
        <location line="+14"/>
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
        <location line="+12"/>
        <source>Loaded %1</source>
        <translation>已加载 %1</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Could not open %1</source>
        <translation>无法打开 %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Cannot Open Part</source>
        <translation>无法打开零件</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Could not open %1.</source>
        <translation>无法打开 %1。</translation>
    </message>
    <message>
        <location line="+11"/>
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
        <location line="+2"/>
        <source>Units</source>
        <translation>单位</translation>
    </message>
    <message>
        <location line="+6"/>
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
        <location line="-10"/>
        <source>%1 (from the file)</source>
        <translation>%1（来自文件）</translation>
    </message>
    <message>
        <location line="+1"/>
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
        <location filename="../ui/views/part_view.cpp" line="+131"/>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <location line="+66"/>
        <location line="+107"/>
        <source>No part loaded.
Open a mesh or CAD file with File ▸ Open…, pick a demo part, or drop a file here.</source>
        <translation>未加载零件。
请通过“文件 ▸ 打开…”打开网格或 CAD 文件，选择演示零件，或将文件拖放到此处。</translation>
    </message>
</context>
</TS>
