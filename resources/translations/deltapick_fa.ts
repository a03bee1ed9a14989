<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fa_IR" sourcelanguage="en">
<context>
    <name>CalibrationStepText</name>
    <message>
        <source>1. Camera intrinsics</source>
        <translation>۱. پارامترهای داخلی دوربین</translation>
    </message>
    <message>
        <source>2. Belt plane</source>
        <translation>۲. صفحه نوار نقاله</translation>
    </message>
    <message>
        <source>3. Belt motion scale</source>
        <translation>۳. مقیاس حرکت نوار نقاله</translation>
    </message>
    <message>
        <source>4. Camera → robot registration</source>
        <translation>۴. ثبت دوربین ← ربات</translation>
    </message>
    <message>
        <source>5. End-to-end check and save</source>
        <translation>۵. بررسی سرتاسری و ذخیره</translation>
    </message>
    <message>
        <source>Hold the %1×%2 chessboard (%3 mm squares) in front of the camera, %4 times: tilted, at different distances, and into every part of the image. The camera finds the corners in each view and fits the lens (focal length, centre, distortion).</source>
        <translation>صفحه شطرنجی %1×%2 (خانه‌های %3 mm) را %4 بار جلوی دوربین نگه دارید: کج، در فاصله‌های مختلف و در همه بخش‌های تصویر. دوربین گوشه‌ها را در هر نما پیدا می‌کند و مدل عدسی (فاصله کانونی، مرکز، اعوجاج) را برازش می‌کند.</translation>
    </message>
    <message>
        <source>Lay the %1×%2 chessboard (%3 mm squares) flat on the belt under the camera and stop the belt. One frame gives the camera&apos;s pose over the belt.</source>
        <translation>صفحه شطرنجی %1×%2 (خانه‌های %3 mm) را صاف روی نوار زیر دوربین بگذارید و نوار را متوقف کنید. یک فریم وضعیت قرارگیری دوربین نسبت به نوار را می‌دهد.</translation>
    </message>
    <message>
        <source>Leave the board where it lies and let the belt carry it about %1 mm downstream, then stop the belt. The encoder counts between the two frames give the belt&apos;s direction and its scale (metres per count).</source>
        <translation>صفحه را همان‌جا که هست رها کنید و بگذارید نوار آن را حدود %1 mm به پایین‌دست ببرد، سپس نوار را متوقف کنید. شمارش انکودر بین دو فریم، جهت نوار و مقیاس آن (متر بر شمارش) را می‌دهد.</translation>
    </message>
    <message>
        <source>Let the belt carry the board into the robot&apos;s reach and touch eight of its corners with the tool tip, at two belt stops %1 mm up- and downstream of the robot&apos;s axis. Five touches are fitted, three validate the fit.</source>
        <translation>بگذارید نوار صفحه را به دسترس ربات ببرد و با نوک ابزار هشت گوشه آن را لمس کنید، در دو توقف نوار به فاصله %1 mm بالادست و پایین‌دست محور ربات. پنج لمس برازش می‌شوند و سه لمس برازش را اعتبارسنجی می‌کنند.</translation>
    </message>
    <message>
        <source>Lay the board somewhere new under the camera. Its corners are located by the camera, carried by the encoder to the robot&apos;s axis and compared with where the robot finds them. Then save the calibration for production.</source>
        <translation>صفحه را در جای تازه‌ای زیر دوربین بگذارید. گوشه‌های آن را دوربین مکان‌یابی می‌کند، انکودر آن‌ها را تا محور ربات منتقل می‌کند و با جایی که ربات آن‌ها را می‌یابد مقایسه می‌شوند. سپس کالیبراسیون را برای تولید ذخیره کنید.</translation>
    </message>
    <message>
        <source>Simulated: on the virtual rig the wizard holds the board up itself (%1 views) and grabs the rendered camera&apos;s frames.</source>
        <translation>شبیه‌سازی: روی سکوی مجازی، ویزارد خودش صفحه را نگه می‌دارد (%1 نما) و فریم‌های دوربین رندرشده را می‌گیرد.</translation>
    </message>
    <message>
        <source>Simulated: the wizard lays the board on the virtual belt and grabs a rendered frame.</source>
        <translation>شبیه‌سازی: ویزارد صفحه را روی نوار مجازی می‌گذارد و یک فریم رندرشده می‌گیرد.</translation>
    </message>
    <message>
        <source>Simulated: the virtual belt carries the board; the encoder counts are the rig&apos;s.</source>
        <translation>شبیه‌سازی: نوار مجازی صفحه را حمل می‌کند؛ شمارش‌های انکودر از سکوی مجازی است.</translation>
    </message>
    <message>
        <source>Simulated: the wizard touches the corners with the virtual tool (touch error %1 mm per axis).</source>
        <translation>شبیه‌سازی: ویزارد گوشه‌ها را با ابزار مجازی لمس می‌کند (خطای لمس %1 mm در هر محور).</translation>
    </message>
    <message>
        <source>Simulated: the board&apos;s true position on the virtual rig is the reference.</source>
        <translation>شبیه‌سازی: موقعیت واقعی صفحه روی سکوی مجازی مرجع است.</translation>
    </message>
    <message>
        <source>Pass: at least %1 views with the board found and a reprojection RMS ≤ %2 px.</source>
        <translation>قبول: دست‌کم %1 نما که صفحه در آن‌ها پیدا شده و RMS بازتصویر ≤ %2 px.</translation>
    </message>
    <message>
        <source>Pass: held-out corners mapped onto the belt with an RMS error ≤ %1 mm.</source>
        <translation>قبول: گوشه‌های کنار گذاشته‌شده با خطای RMS ≤ %1 mm روی نوار نگاشت شده‌اند.</translation>
    </message>
    <message>
        <source>Pass: the corners&apos; displacements agree to ≤ %1 mm RMS.</source>
        <translation>قبول: جابه‌جایی گوشه‌ها تا ≤ %1 mm RMS با هم سازگارند.</translation>
    </message>
    <message>
        <source>Pass: fit and validation RMS ≤ %1 mm.</source>
        <translation>قبول: RMS برازش و اعتبارسنجی ≤ %1 mm.</translation>
    </message>
    <message>
        <source>Pass: every corner within %1 mm at the robot&apos;s axis.</source>
        <translation>قبول: همه گوشه‌ها در محور ربات در محدوده %1 mm.</translation>
    </message>
    <message>
        <source>%1 of %2 views</source>
        <translation>%1 از %2 نما</translation>
    </message>
    <message>
        <source>%1 of %2 stages (frame, corners, solve)</source>
        <translation>%1 از %2 مرحله (فریم، گوشه‌ها، حل)</translation>
    </message>
    <message>
        <source>Views with the board found</source>
        <translation>نماهایی که صفحه در آن‌ها پیدا شد</translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation>%1 از %2</translation>
    </message>
    <message>
        <source>Reprojection RMS</source>
        <translation>RMS بازتصویر</translation>
    </message>
    <message>
        <source>%1 px</source>
        <translation>%1 px</translation>
    </message>
    <message>
        <source>Worst view RMS</source>
        <translation>RMS بدترین نما</translation>
    </message>
    <message>
        <source>Image covered by corners</source>
        <translation>پوشش تصویر با گوشه‌ها</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>Focal length</source>
        <translation>فاصله کانونی</translation>
    </message>
    <message>
        <source>Held-out corners RMS</source>
        <translation>RMS گوشه‌های کنار گذاشته‌شده</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>Held-out corners max</source>
        <translation>بیشینه گوشه‌های کنار گذاشته‌شده</translation>
    </message>
    <message>
        <source>Camera above the belt</source>
        <translation>ارتفاع دوربین بالای نوار</translation>
    </message>
    <message>
        <source>Conveyor scale</source>
        <translation>مقیاس نوار نقاله</translation>
    </message>
    <message>
        <source>%1 µm/count (%2 counts/m)</source>
        <translation>%1 µm/count (%2 counts/m)</translation>
    </message>
    <message>
        <source>Displacement residual</source>
        <translation>باقیمانده جابه‌جایی</translation>
    </message>
    <message>
        <source>Board rotation between frames</source>
        <translation>چرخش صفحه بین فریم‌ها</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>Measured belt speed at full set-point</source>
        <translation>سرعت اندازه‌گیری‌شده نوار در مقدار مطلوب کامل</translation>
    </message>
    <message>
        <source>%1 m/s (rated %2 m/s)</source>
        <translation>%1 m/s (نامی %2 m/s)</translation>
    </message>
    <message>
        <source>Fit RMS</source>
        <translation>RMS برازش</translation>
    </message>
    <message>
        <source>%1 mm (%2 points)</source>
        <translation>%1 mm (%2 نقطه)</translation>
    </message>
    <message>
        <source>Leave-one-out RMS</source>
        <translation>RMS حذف‌یکی (Leave-one-out)</translation>
    </message>
    <message>
        <source>Validation RMS</source>
        <translation>RMS اعتبارسنجی</translation>
    </message>
    <message>
        <source>Validation max</source>
        <translation>بیشینه اعتبارسنجی</translation>
    </message>
    <message>
        <source>Corners checked</source>
        <translation>گوشه‌های بررسی‌شده</translation>
    </message>
    <message>
        <source>Carried to the robot&apos;s axis</source>
        <translation>منتقل‌شده تا محور ربات</translation>
    </message>
    <message>
        <source>%1 counts</source>
        <translation>%1 شمارش</translation>
    </message>
    <message>
        <source>Error at the robot&apos;s axis, RMS</source>
        <translation>خطا در محور ربات، RMS</translation>
    </message>
    <message>
        <source>Error at the robot&apos;s axis, max</source>
        <translation>خطا در محور ربات، بیشینه</translation>
    </message>
</context>
<context>
    <name>CellScene</name>
    <message>
        <source>belt robotFromBelt: not a finite transform; belt not drawn</source>
        <translation>نوار robotFromBelt: تبدیل متناهی نیست؛ نوار رسم نشد</translation>
    </message>
    <message>
        <source>belt width: %1 m is not a positive length; belt not drawn</source>
        <translation>عرض نوار: %1 m طول مثبتی نیست؛ نوار رسم نشد</translation>
    </message>
    <message>
        <source>belt x range: %1 … %2 m is not a finite stretch with xMin &lt; xMax; belt not drawn</source>
        <translation>بازه x نوار: %1 … %2 m بازه متناهی با xMin &lt; xMax نیست؛ نوار رسم نشد</translation>
    </message>
    <message>
        <source>pick window direction: (%1, %2) is not a finite, non-zero vector; window not drawn</source>
        <translation>جهت پنجره برداشتن: (%1, %2) بردار متناهی و غیرصفر نیست؛ پنجره رسم نشد</translation>
    </message>
    <message>
        <source>pick window begin/end: %1 … %2 m is not a finite stretch with begin &lt; end; window not drawn</source>
        <translation>ابتدا/انتهای پنجره برداشتن: %1 … %2 m بازه متناهی با ابتدا &lt; انتها نیست؛ پنجره رسم نشد</translation>
    </message>
    <message numerus="yes">
        <source>parts: %n not drawn (track #%1 at (%2, %3, %4) m, φ %5 rad is not finite)</source>
        <translation>
            <numerusform>قطعه‌ها: %n قطعه رسم نشد (ردیابی #%1 در (%2, %3, %4) m، φ %5 rad متناهی نیست)</numerusform>
        </translation>
    </message>
    <message>
        <source>tool pose: (%1, %2, %3) m, φ %4 rad is not finite; tool not drawn</source>
        <translation>وضعیت ابزار: (%1, %2, %3) m، φ %4 rad متناهی نیست؛ ابزار رسم نشد</translation>
    </message>
</context>
<context>
    <name>CellScenePainter</name>
    <message>
        <source>belt</source>
        <translation>نوار</translation>
    </message>
    <message>
        <source>pick window</source>
        <translation>پنجره برداشتن</translation>
    </message>
    <message>
        <source>r(z) at the belt = %1 mm</source>
        <translation>r(z) در سطح نوار = %1 mm</translation>
    </message>
    <message>
        <source>r(z) = %1 mm</source>
        <translation>r(z) = %1 mm</translation>
    </message>
    <message>
        <source>#%1 next</source>
        <translation>#%1 بعدی</translation>
    </message>
    <message>
        <source>#%1</source>
        <translation>#%1</translation>
    </message>
    <message>
        <source>usable workspace</source>
        <translation>فضای کاری قابل استفاده</translation>
    </message>
    <message>
        <source>trajectory</source>
        <translation>مسیر حرکت</translation>
    </message>
    <message>
        <source>next pick</source>
        <translation>برداشتن بعدی</translation>
    </message>
</context>
<context>
    <name>CommandLine</name>
    <message>
        <source>DeltaPick: operator application for camera-guided 4-DOF delta picking robots.</source>
        <translation>DeltaPick: برنامه اپراتور برای ربات‌های دلتای برداشتن ۴ درجه آزادی با هدایت دوربین.</translation>
    </message>
    <message>
        <source>Read the robot configuration (JSON) from &lt;file&gt;. Default: the user&apos;s deltapick.json; when that does not exist the documented defaults are used.</source>
        <translation>پیکربندی ربات (JSON) را از &lt;file&gt; بخوان. پیش‌فرض: فایل deltapick.json کاربر؛ اگر وجود نداشته باشد مقادیر پیش‌فرض مستند به کار می‌روند.</translation>
    </message>
    <message>
        <source>file</source>
        <translation>file</translation>
    </message>
    <message>
        <source>Render the main window offscreen to the PNG &lt;file&gt; and exit (for documentation and tests). On the cell page the virtual cell is started and shown running for about ten seconds first.</source>
        <translation>پنجره اصلی را بیرون از صفحه در فایل PNG &lt;file&gt; رندر کن و خارج شو (برای مستندات و آزمون‌ها). در صفحه سلول، ابتدا سلول مجازی راه‌اندازی می‌شود و حدود ده ثانیه در حال کار نشان داده می‌شود.</translation>
    </message>
    <message>
        <source>page</source>
        <translation>page</translation>
    </message>
    <message>
        <source>Window language: system (follow the system locale), en (English) or fa (Persian, right to left). Remembered for the next start.</source>
        <translation>زبان پنجره: system (پیروی از زبان سیستم)، en (انگلیسی) یا fa (فارسی، راست به چپ). برای اجرای بعدی به خاطر سپرده می‌شود.</translation>
    </message>
    <message>
        <source>language</source>
        <translation>language</translation>
    </message>
    <message>
        <source>--language %1: expected system, en or fa</source>
        <translation>‎--language %1: مقدار system، en یا fa انتظار می‌رفت</translation>
    </message>
    <message>
        <source>Open on &lt;page&gt;: cell (the live cell, default), manual (jog and teach), plots, alarms or explorer (the kinematics explorer).</source>
        <translation>باز شدن روی &lt;page&gt;: cell (سلول کاری زنده، پیش‌فرض)، manual (جاگ و آموزش نقطه)، plots (نمودارها)، alarms (هشدارها) یا explorer (کاوشگر سینماتیک).</translation>
    </message>
    <message>
        <source>--page %1: expected cell, manual, plots, alarms or explorer</source>
        <translation>--page %1: یکی از cell، manual، plots، alarms یا explorer انتظار می‌رفت</translation>
    </message>
</context>
<context>
    <name>DeviceStatus</name>
    <message>
        <source>disconnected</source>
        <translation>قطع</translation>
    </message>
    <message>
        <source>connected by Start</source>
        <translation>با شروع وصل می‌شود</translation>
    </message>
    <message>
        <source>connected, not enabled</source>
        <translation>وصل، فعال نشده</translation>
    </message>
    <message>
        <source>enabled, idle</source>
        <translation>فعال، بیکار</translation>
    </message>
    <message>
        <source>enabled, moving</source>
        <translation>فعال، در حال حرکت</translation>
    </message>
    <message>
        <source>stopping</source>
        <translation>در حال توقف</translation>
    </message>
    <message>
        <source>FAULT</source>
        <translation>خطا</translation>
    </message>
    <message>
        <source>E-STOP</source>
        <translation>توقف اضطراری</translation>
    </message>
    <message>
        <source>unknown state</source>
        <translation>وضعیت نامشخص</translation>
    </message>
    <message>
        <source>not connected</source>
        <translation>وصل نیست</translation>
    </message>
    <message>
        <source> (firmware %1)</source>
        <translation> (فریم‌ور %1)</translation>
    </message>
    <message>
        <source>connected%1, waiting for status</source>
        <translation>وصل%1، در انتظار وضعیت</translation>
    </message>
    <message>
        <source>E-STOP input open (the e-stop chain is broken or pressed)</source>
        <translation>ورودی توقف اضطراری باز است (زنجیره توقف اضطراری قطع شده یا دکمه فشرده شده است)</translation>
    </message>
    <message>
        <source>connected%1, tripped at power-up (%2): cleared by Start</source>
        <translation>وصل%1، هنگام روشن شدن تریپ شده (%2): با شروع پاک می‌شود</translation>
    </message>
    <message>
        <source>TRIPPED: %1</source>
        <translation>تریپ شده: %1</translation>
    </message>
    <message>
        <source>connected%1, untripped</source>
        <translation>وصل%1، تریپ نشده</translation>
    </message>
    <message>
        <source>running, %1 frames/s</source>
        <translation>در حال کار، %1 فریم بر ثانیه</translation>
    </message>
</context>
<context>
    <name>JogCommand</name>
    <message>
        <source>continuous</source>
        <translation>پیوسته</translation>
    </message>
    <message>
        <source>0.1°</source>
        <translation>0.1°</translation>
    </message>
    <message>
        <source>1°</source>
        <translation>1°</translation>
    </message>
    <message>
        <source>5°</source>
        <translation>5°</translation>
    </message>
    <message>
        <source>0.1 mm / 0.1°</source>
        <translation>0.1 mm / 0.1°</translation>
    </message>
    <message>
        <source>1 mm / 1°</source>
        <translation>1 mm / 1°</translation>
    </message>
    <message>
        <source>10 mm / 5°</source>
        <translation>10 mm / 5°</translation>
    </message>
    <message>
        <source>step refused: axis %1, direction %2 is not a jog axis</source>
        <translation>گام رد شد: محور %1، جهت %2 محور جاگ نیست</translation>
    </message>
    <message>
        <source>step refused: step %1 for %2 must be positive</source>
        <translation>گام رد شد: گام %1 برای %2 باید مثبت باشد</translation>
    </message>
    <message>
        <source>step refused: the measured pose is not a number</source>
        <translation>گام رد شد: وضعیت اندازه‌گیری‌شده عدد نیست</translation>
    </message>
    <message>
        <source>step refused: the measured joint angles are not numbers</source>
        <translation>گام رد شد: زاویه‌های اندازه‌گیری‌شده مفصل‌ها عدد نیستند</translation>
    </message>
    <message>
        <source>step refused: %1 at %2° has no pose (%3)</source>
        <translation>گام رد شد: %1 در %2° وضعیتی ندارد (%3)</translation>
    </message>
</context>
<context>
    <name>Language</name>
    <message>
        <source>language %1 is not shipped (available: %2)</source>
        <translation>زبان %1 همراه برنامه نیست (موجود: %2)</translation>
    </message>
    <message>
        <source>the %1 translation is missing from this build</source>
        <translation>ترجمه %1 در این ساخت وجود ندارد</translation>
    </message>
</context>
<context>
    <name>OverlayPainter</name>
    <message>
        <source>Top view</source>
        <translation>نمای بالا</translation>
    </message>
    <message>
        <source>Side view</source>
        <translation>نمای جانبی</translation>
    </message>
    <message>
        <source>x–y plane, looking down</source>
        <translation>صفحه x–y، نگاه از بالا</translation>
    </message>
    <message>
        <source>x–z plane, looking along +y</source>
        <translation>صفحه x–z، نگاه در امتداد +y</translation>
    </message>
    <message>
        <source>[mm]</source>
        <translation>[mm]</translation>
    </message>
    <message>
        <source>φ = %1°</source>
        <translation>φ = %1°</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>upper arm</source>
        <translation>بازوی بالایی</translation>
    </message>
    <message>
        <source>forearm pair</source>
        <translation>جفت ساعد</translation>
    </message>
    <message>
        <source>platform</source>
        <translation>سکو</translation>
    </message>
    <message>
        <source>usable workspace</source>
        <translation>فضای کاری قابل استفاده</translation>
    </message>
    <message>
        <source>ISO 9283 test cube</source>
        <translation>مکعب آزمون ISO 9283</translation>
    </message>
    <message>
        <source>trajectory</source>
        <translation>مسیر حرکت</translation>
    </message>
    <message>
        <source>refused target</source>
        <translation>هدف ردشده</translation>
    </message>
    <message>
        <source>last valid pose</source>
        <translation>آخرین وضعیت معتبر</translation>
    </message>
    <message>
        <source>No pose</source>
        <translation>بدون وضعیت</translation>
    </message>
    <message>
        <source> — showing the last valid pose (grey)</source>
        <translation> — نمایش آخرین وضعیت معتبر (خاکستری)</translation>
    </message>
    <message>
        <source>x %1  y %2  z %3 mm   φ %4°</source>
        <translation>x %1  y %2  z %3 mm   φ %4°</translation>
    </message>
</context>
<context>
    <name>PlatformText</name>
    <message>
        <source>Articulated plate (default)</source>
        <translation>صفحه مفصل‌دار (پیش‌فرض)</translation>
    </message>
    <message>
        <source>Paper rigid plate (reproduction only)</source>
        <translation>صفحه صلب مقاله (فقط بازتولید)</translation>
    </message>
    <message>
        <source>Three arms + rotary axis</source>
        <translation>سه بازو + محور دوار</translation>
    </message>
    <message>
        <source>Par4-like travelling plate: two translating bars joined by a parallelogram that turns the tool through a gear ratio. The physically valid 4-DOF model and the default.</source>
        <translation>صفحه متحرک شبیه Par4: دو میله انتقالی که با یک متوازی‌الاضلاع به هم متصل‌اند و ابزار را با یک نسبت چرخ‌دنده می‌چرخانند. مدل ۴ درجه آزادی معتبر از نظر فیزیکی و پیش‌فرض.</translation>
    </message>
    <message>
        <source>The paper&apos;s rigid plate on four single rods. For reproducing the paper only: on a real mechanism this model cannot make the tool rotation φ controllable (parallel singularity everywhere), so it has no usable workspace.</source>
        <translation>صفحه صلب مقاله روی چهار میله تکی. فقط برای بازتولید مقاله: روی یک مکانیزم واقعی این مدل نمی‌تواند چرخش ابزار φ را کنترل‌پذیر کند (تکینگی موازی در همه جا)، بنابراین فضای کاری قابل استفاده ندارد.</translation>
    </message>
    <message>
        <source>Classic three-arm delta for x, y, z plus a separate rotary axis for φ (θ4 = φ + offset).</source>
        <translation>دلتای کلاسیک سه‌بازویی برای x، y، z به‌اضافه یک محور دوار جداگانه برای φ (θ4 = φ + offset).</translation>
    </message>
</context>
<context>
    <name>PoseAssessment</name>
    <message>
        <source>this platform model has no usable workspace</source>
        <translation>این مدل سکو فضای کاری قابل استفاده ندارد</translation>
    </message>
    <message>
        <source>outside the usable workspace by %1 mm</source>
        <translation>به اندازه %1 mm بیرون از فضای کاری قابل استفاده</translation>
    </message>
    <message>
        <source>θ%1 %2° from its limit</source>
        <translation>θ%1 به فاصله %2° از حد خود</translation>
    </message>
    <message>
        <source>θ4 %1° from its limit</source>
        <translation>θ4 به فاصله %1° از حد خود</translation>
    </message>
    <message>
        <source>near a serial singularity (an arm almost stretched or folded)</source>
        <translation>نزدیک تکینگی سری (یک بازو تقریباً کشیده یا تاشده است)</translation>
    </message>
    <message>
        <source>near a parallel singularity (the platform gains a free motion)</source>
        <translation>نزدیک تکینگی موازی (سکو یک حرکت آزاد پیدا می‌کند)</translation>
    </message>
    <message>
        <source>reachable, %1 mm inside the usable workspace</source>
        <translation>دست‌یافتنی، %1 mm درون فضای کاری قابل استفاده</translation>
    </message>
    <message>
        <source>reachable, limit near: %1</source>
        <translation>دست‌یافتنی، نزدیک حد: %1</translation>
    </message>
</context>
<context>
    <name>RobotPainter</name>
    <message>
        <source>No usable workspace for this platform model: no pose passes the reach, limit and singularity checks at every sampled φ</source>
        <translation>این مدل سکو فضای کاری قابل استفاده ندارد: هیچ وضعیتی در همه φهای نمونه‌برداری‌شده از بررسی‌های دسترسی، حد و تکینگی عبور نمی‌کند</translation>
    </message>
    <message>
        <source>r(z) = %1 mm</source>
        <translation>r(z) = %1 mm</translation>
    </message>
    <message>
        <source>z outside the usable workspace (%1 … %2 mm)</source>
        <translation>z بیرون از فضای کاری قابل استفاده (%1 … %2 mm)</translation>
    </message>
    <message>
        <source>usable workspace</source>
        <translation>فضای کاری قابل استفاده</translation>
    </message>
    <message>
        <source>ISO 9283 cube %1 mm</source>
        <translation>مکعب ISO 9283 ‏%1 mm</translation>
    </message>
    <message>
        <source>z = %1 mm</source>
        <translation>z = %1 mm</translation>
    </message>
    <message>
        <source>target</source>
        <translation>هدف</translation>
    </message>
    <message>
        <source>θ%1</source>
        <translation>θ%1</translation>
    </message>
</context>
<context>
    <name>SettingsPages</name>
    <message>
        <source>Drive bus %1</source>
        <translation>باس درایو %1</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>نام</translation>
    </message>
    <message>
        <source>Transport</source>
        <translation>انتقال</translation>
    </message>
    <message>
        <source>Modbus RTU (serial)</source>
        <translation>Modbus RTU (سریال)</translation>
    </message>
    <message>
        <source>Modbus TCP gateway</source>
        <translation>درگاه Modbus TCP</translation>
    </message>
    <message>
        <source>Serial port</source>
        <translation>پورت سریال</translation>
    </message>
    <message>
        <source>Baud rate</source>
        <translation>نرخ باد (Baud)</translation>
    </message>
    <message>
        <source>not a whole number</source>
        <translation>عدد صحیح نیست</translation>
    </message>
    <message>
        <source>Parity</source>
        <translation>توازن (Parity)</translation>
    </message>
    <message>
        <source>none</source>
        <translation>هیچ</translation>
    </message>
    <message>
        <source>even</source>
        <translation>زوج</translation>
    </message>
    <message>
        <source>odd</source>
        <translation>فرد</translation>
    </message>
    <message>
        <source>Data bits</source>
        <translation>بیت‌های داده</translation>
    </message>
    <message>
        <source>Stop bits</source>
        <translation>بیت‌های توقف</translation>
    </message>
    <message>
        <source>Reply timeout</source>
        <translation>مهلت پاسخ</translation>
    </message>
    <message>
        <source>ms</source>
        <translation>ms</translation>
    </message>
    <message>
        <source>Retries</source>
        <translation>تلاش‌های مجدد</translation>
    </message>
    <message>
        <source>TCP gateway host</source>
        <translation>میزبان درگاه TCP</translation>
    </message>
    <message>
        <source>TCP port</source>
        <translation>پورت TCP</translation>
    </message>
    <message>
        <source>Drive %1 slave ID</source>
        <translation>شناسه slave درایو %1</translation>
    </message>
    <message>
        <source>Drive %1 moves joint</source>
        <translation>درایو %1 مفصل را حرکت می‌دهد</translation>
    </message>
    <message>
        <source>(0-based)</source>
        <translation>(شروع از 0)</translation>
    </message>
    <message>
        <source>Mechanism</source>
        <translation>مکانیزم</translation>
    </message>
    <message>
        <source>Platform</source>
        <translation>سکو</translation>
    </message>
    <message>
        <source>paper rigid plate</source>
        <translation>صفحه صلب مقاله</translation>
    </message>
    <message>
        <source>articulated plate</source>
        <translation>صفحه مفصل‌دار</translation>
    </message>
    <message>
        <source>three arms + rotary axis</source>
        <translation>سه بازو + محور دوار</translation>
    </message>
    <message>
        <source>m</source>
        <translation>m</translation>
    </message>
    <message>
        <source>rad</source>
        <translation>rad</translation>
    </message>
    <message>
        <source>Base radius R1</source>
        <translation>شعاع پایه R1</translation>
    </message>
    <message>
        <source>Platform radius R2</source>
        <translation>شعاع سکو R2</translation>
    </message>
    <message>
        <source>Upper arm L1</source>
        <translation>بازوی بالایی L1</translation>
    </message>
    <message>
        <source>Forearm L2</source>
        <translation>ساعد L2</translation>
    </message>
    <message>
        <source>Arm %1 azimuth</source>
        <translation>سمت (آزیموت) بازوی %1</translation>
    </message>
    <message>
        <source>Attachment offset β</source>
        <translation>آفست اتصال β</translation>
    </message>
    <message>
        <source>Plate gear ratio k</source>
        <translation>نسبت چرخ‌دنده صفحه k</translation>
    </message>
    <message>
        <source>Rotary offset</source>
        <translation>آفست محور دوار</translation>
    </message>
    <message>
        <source>Elbow branch</source>
        <translation>شاخه آرنج</translation>
    </message>
    <message>
        <source>out</source>
        <translation>بیرون</translation>
    </message>
    <message>
        <source>in</source>
        <translation>درون</translation>
    </message>
    <message>
        <source>Joint limits</source>
        <translation>حدود مفصل‌ها</translation>
    </message>
    <message>
        <source>Joint %1 minimum</source>
        <translation>کمینه مفصل %1</translation>
    </message>
    <message>
        <source>Joint %1 maximum</source>
        <translation>بیشینه مفصل %1</translation>
    </message>
    <message>
        <source>Rotary joint limit</source>
        <translation>حد مفصل دوار</translation>
    </message>
    <message>
        <source>Tool rotation limit</source>
        <translation>حد چرخش ابزار</translation>
    </message>
    <message>
        <source>Ball joint limit</source>
        <translation>حد مفصل کروی</translation>
    </message>
    <message>
        <source>Motor speed limit</source>
        <translation>حد سرعت موتور</translation>
    </message>
    <message>
        <source>rpm</source>
        <translation>rpm</translation>
    </message>
    <message>
        <source>Gear ratio N</source>
        <translation>نسبت گیربکس N</translation>
    </message>
    <message>
        <source>Joint acceleration limit</source>
        <translation>حد شتاب مفصل</translation>
    </message>
    <message>
        <source>rad/s²</source>
        <translation>rad/s²</translation>
    </message>
    <message>
        <source>Joint jerk limit</source>
        <translation>حد جرک (نرخ تغییر شتاب) مفصل</translation>
    </message>
    <message>
        <source>rad/s³</source>
        <translation>rad/s³</translation>
    </message>
    <message>
        <source>Control law</source>
        <translation>قانون کنترل</translation>
    </message>
    <message>
        <source>Kp</source>
        <translation>Kp</translation>
    </message>
    <message>
        <source>1/s</source>
        <translation>1/s</translation>
    </message>
    <message>
        <source>Ki</source>
        <translation>Ki</translation>
    </message>
    <message>
        <source>1/s²</source>
        <translation>1/s²</translation>
    </message>
    <message>
        <source>Kd</source>
        <translation>Kd</translation>
    </message>
    <message>
        <source>Derivative filter τd</source>
        <translation>فیلتر مشتق τd</translation>
    </message>
    <message>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <source>Output clamp (0 = none)</source>
        <translation>محدودکننده خروجی (0 = بدون)</translation>
    </message>
    <message>
        <source>rad/s</source>
        <translation>rad/s</translation>
    </message>
    <message>
        <source>Integral bound (0 = none)</source>
        <translation>کران انتگرال (0 = بدون)</translation>
    </message>
    <message>
        <source>rad·s</source>
        <translation>rad·s</translation>
    </message>
    <message>
        <source>Bus delay compensation</source>
        <translation>جبران تأخیر باس</translation>
    </message>
    <message>
        <source>cycles</source>
        <translation>چرخه</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>دوربین</translation>
    </message>
    <message>
        <source>Device index</source>
        <translation>اندیس دستگاه</translation>
    </message>
    <message>
        <source>(/dev/videoN)</source>
        <translation>(/dev/videoN)</translation>
    </message>
    <message>
        <source>Device path (empty = index)</source>
        <translation>مسیر دستگاه (خالی = اندیس)</translation>
    </message>
    <message>
        <source>Width</source>
        <translation>عرض</translation>
    </message>
    <message>
        <source>px</source>
        <translation>px</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>ارتفاع</translation>
    </message>
    <message>
        <source>Frame rate</source>
        <translation>نرخ فریم</translation>
    </message>
    <message>
        <source>Colour classes</source>
        <translation>کلاس‌های رنگ</translation>
    </message>
    <message>
        <source>Colour-class file</source>
        <translation>فایل کلاس‌های رنگ</translation>
    </message>
</context>
<context>
    <name>StartupConfig</name>
    <message>
        <source>configuration file %1 does not exist</source>
        <translation>فایل پیکربندی %1 وجود ندارد</translation>
    </message>
    <message>
        <source>%1 was not accepted</source>
        <translation>%1 پذیرفته نشد</translation>
    </message>
    <message numerus="yes">
        <source> (and %n more problem(s))</source>
        <translation>
            <numerusform> (و %n مشکل دیگر)</numerusform>
        </translation>
    </message>
    <message>
        <source>Configuration ignored: %1%2 — using defaults</source>
        <translation>پیکربندی نادیده گرفته شد: %1%2 — مقادیر پیش‌فرض به کار می‌روند</translation>
    </message>
    <message>
        <source>Configuration warning: %1%2</source>
        <translation>اخطار پیکربندی: %1%2</translation>
    </message>
    <message>
        <source>Configuration: built-in defaults</source>
        <translation>پیکربندی: مقادیر پیش‌فرض داخلی</translation>
    </message>
    <message>
        <source>Configuration: built-in defaults (%1 refused)</source>
        <translation>پیکربندی: مقادیر پیش‌فرض داخلی (%1 رد شد)</translation>
    </message>
    <message>
        <source>Configuration: %1</source>
        <translation>پیکربندی: %1</translation>
    </message>
    <message>
        <source>could not write the default configuration to %1: %2</source>
        <translation>نوشتن پیکربندی پیش‌فرض در %1 ممکن نشد: %2</translation>
    </message>
    <message>
        <source>Configuration: %1 (first run: written with the defaults)</source>
        <translation>پیکربندی: %1 (اجرای نخست: با مقادیر پیش‌فرض نوشته شد)</translation>
    </message>
</context>
<context>
    <name>TrackLabels</name>
    <message>
        <source>#%1 tentative</source>
        <translation>#%1 آزمایشی</translation>
    </message>
    <message>
        <source>#%1 picking</source>
        <translation>#%1 در حال برداشتن</translation>
    </message>
    <message>
        <source>#%1</source>
        <translation>#%1</translation>
    </message>
</context>
<context>
    <name>deltapick::ui::AlarmTableModel</name>
    <message>
        <source>%1 (not kept)</source>
        <translation>%1 (نگه‌داری نشده)</translation>
    </message>
    <message>
        <source>Shown only here: this alarm is not in the production database.</source>
        <translation>فقط اینجا نشان داده می‌شود: این هشدار در پایگاه داده تولید نیست.</translation>
    </message>
    <message>
        <source>Not acknowledged yet.</source>
        <translation>هنوز تأیید نشده است.</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>زمان</translation>
    </message>
    <message>
        <source>Severity</source>
        <translation>شدت</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>منبع</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>پیام</translation>
    </message>
    <message>
        <source>Acknowledged at</source>
        <translation>زمان تأیید</translation>
    </message>
</context>
<context>
    <name>deltapick::ui::AlarmsPanel</name>
    <message>
        <source>Unacknowledged only</source>
        <translation>فقط تأییدنشده‌ها</translation>
    </message>
    <message>
        <source>All severities</source>
        <translation>همه سطوح شدت</translation>
    </message>
    <message>
        <source>Alarms</source>
        <translation>هشدارها</translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation>اخطارها</translation>
    </message>
    <message>
        <source>Information</source>
        <translation>اطلاعات</translation>
    </message>
    <message>
        <source>The run whose alarms are listed; earlier runs are the history.</source>
        <translation>اجرایی که هشدارهای آن فهرست شده‌اند؛ اجراهای قبلی تاریخچه هستند.</translation>
    </message>
    <message>
        <source>Acknowledge selected</source>
        <translation>تأیید موارد انتخاب‌شده</translation>
    </message>
    <message>
        <source>Acknowledge all</source>
        <translation>تأیید همه</translation>
    </message>
    <message>
        <source>Acknowledge every listed alarm.</source>
        <translation>همه هشدارهای فهرست‌شده را تأیید کن.</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>خروجی CSV…</translation>
    </message>
    <message>
        <source>Save the listed alarms (filters apply) as CSV.</source>
        <translation>هشدارهای فهرست‌شده (با اعمال فیلترها) را به صورت CSV ذخیره کن.</translation>
    </message>
    <message>
        <source>Run:</source>
        <translation>اجرا:</translation>
    </message>
    <message>
        <source>This session</source>
        <translation>این نشست</translation>
    </message>
    <message>
        <source>This run (#%1)</source>
        <translation>این اجرا (#%1)</translation>
    </message>
    <message>
        <source>All runs</source>
        <translation>همه اجراها</translation>
    </message>
    <message>
        <source>Run #%1, %2 %3</source>
        <translation>اجرای #%1، %2 %3</translation>
    </message>
    <message>
        <source>The production database is not open: alarms are listed from memory and not kept.</source>
        <translation>پایگاه داده تولید باز نیست: هشدارها از حافظه فهرست می‌شوند و نگه‌داری نمی‌شوند.</translation>
    </message>
    <message>
        <source>Cannot read the alarms from the production database: %1</source>
        <translation>خواندن هشدارها از پایگاه داده تولید ممکن نیست: %1</translation>
    </message>
    <message>
        <source>Cannot count the unacknowledged alarms: %1</source>
        <translation>شمارش هشدارهای تأییدنشده ممکن نیست: %1</translation>
    </message>
    <message>
        <source>The production database failed: %1. Alarms it could not store are listed as not kept.</source>
        <translation>پایگاه داده تولید از کار افتاد: %1. هشدارهایی که نتوانست ذخیره کند «نگه‌داری نشده» فهرست می‌شوند.</translation>
    </message>
    <message>
        <source>No database: alarms are shown but not kept.</source>
        <translation>بدون پایگاه داده: هشدارها نشان داده می‌شوند اما نگه‌داری نمی‌شوند.</translation>
    </message>
    <message>
        <source>Could not acknowledge: %1</source>
        <translation>تأیید ممکن نشد: %1</translation>
    </message>
    <message>
        <source>cannot export the alarms to %1: %2</source>
        <translation>خروجی گرفتن هشدارها در %1 ممکن نیست: %2</translation>
    </message>
    <message>
        <source>Export alarms as CSV</source>
        <translation>خروجی هشدارها به صورت CSV</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>فایل‌های CSV (*.csv)</translation>
    </message>
    <message>
        <source>Saved the alarms to %1.</source>
        <translation>هشدارها در %1 ذخیره شدند.</translation>
    </message>
</context>
<context>
    <name>deltapick::ui::CalibrationStepPage</name>
    <message>
        <source>Measured</source>
        <translation>اندازه‌گیری‌شده</translation>
    </message>
    <message>
        <source>Retry</source>
        <translation>تلاش دوباره</translation>
    </message>
    <message>
        <source>Run this step again with new frames</source>
        <translation>این مرحله را با فریم‌های جدید دوباره اجرا کن</translation>
    </message>
    <message>
        <source>Save calibration</source>
        <translation>ذخیره کالیبراسیون</translation>
    </message>
    <message>
        <source>Running…</source>
        <translation>در حال اجرا…</translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation>متوقف شد</translation>
    </message>
    <message>
        <source>PASS</source>
        <translation>قبول</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>رد</translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation>اخطار: %1</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>ذخیره نشد: %1</translation>
    </message>
    <message>
        <source>Saved to %1:
%2</source>
        <translation>در %1 ذخیره شد:
%2</translation>
    </message>
</context>
<context>
    <name>deltapick::ui::CalibrationWizard</name>
    <message>
        <source>Calibration wizard</source>
        <translation>ویزارد کالیبراسیون</translation>
    </message>
</context>
<context>
    <name>deltapick::ui::CellControlBar</name>
    <message>
        <source>&amp;Start</source>
        <translation>&amp;شروع</translation>
    </message>
    <message>
        <source>Connect and enable the drives, start the conveyor and pick</source>
        <translation>درایوها را وصل و فعال کن، نوار نقاله را راه بینداز و برداشتن را آغاز کن</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>&amp;مکث</translation>
    </message>
    <message>
        <source>Finish the current pick, then hold</source>
        <translation>برداشتن جاری را تمام کن، سپس نگه دار</translation>
    </message>
    <message>
        <source>&amp;Resume</source>
        <translation>&amp;ادامه</translation>
    </message>
    <message>
        <source>Conveyor up to speed, then pick again</source>
        <translation>نوار نقاله به سرعت برسد، سپس دوباره برداشتن</translation>
    </message>
    <message>
        <source>S&amp;top</source>
        <translation>&amp;توقف</translation>
    </message>
    <message>
        <source>Finish the current pick, stop the conveyor, disable the drives</source>
        <translation>برداشتن جاری را تمام کن، نوار نقاله را متوقف کن، درایوها را غیرفعال کن</translation>
    </message>
    <message>
        <source>Re&amp;cover</source>
        <translation>&amp;بازیابی</translation>
    </message>
    <message>
        <source>Reset the drives and the IO board, lift the tool clear; the cell is then paused</source>
        <translation>درایوها و برد IO را بازنشانی کن، ابزار را بالا و آزاد ببر؛ سپس سلول کاری در حالت مکث است</translation>
    </message>
    <message>
        <source>E-STOP</source>
        <translation>توقف اضطراری</translation>
    </message>
    <message>
        <source>Emergency stop: drives stopped at once, conveyor and vacuum off (Esc or F12)</source>
        <translation>توقف اضطراری: درایوها فوراً متوقف، نوار نقاله و مکش خاموش (Esc یا F12)</translation>
    </message>
    <message>
        <source>Emergency stop</source>
        <translation>توقف اضطراری</translation>
    </message>
    <message>
        <source>no cell connected</source>
        <translation>هیچ سلول کاری وصل نیست</translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <source>NO CELL — %1</source>
        <translation>بدون سلول — %1</translation>
    </message>
</context>
<context>
    <name>deltapick::ui::CellPage</name>
    <message>
        <source>&lt;b&gt;Virtual rig (simulated)&lt;/b&gt; — no hardware is configured, so the cell runs on the in-process virtual rig: drives, IO board, conveyor, parts and camera are simulated in real time. The robot moves only after Start.</source>
        <translation>&lt;b&gt;سکوی مجازی (شبیه‌سازی)&lt;/b&gt; — هیچ سخت‌افزاری پیکربندی نشده است، بنابراین سلول کاری روی سکوی مجازی درون‌فرایندی کار می‌کند: درایوها، برد IO، نوار نقاله، قطعه‌ها و دوربین به‌صورت بلادرنگ شبیه‌سازی می‌شوند. ربات فقط پس از «شروع» حرکت می‌کند.</translation>
    </message>
    <message>
        <source>The virtual rig (simulated) connects when this page is first shown.</source>
        <translation>سکوی مجازی (شبیه‌سازی) هنگام اولین نمایش این صفحه وصل می‌شود.</translation>
    </message>
    <message>
        <source>not connected</source>
        <translation>وصل نیست</translation>
    </message>
    <message>
        <source>Connecting to the virtual rig (simulated)…</source>
        <translation>در حال اتصال به سکوی مجازی (شبیه‌سازی)…</translation>
    </message>
    <message>
        <source>connecting to the virtual rig (simulated)</source>
        <translation>در حال اتصال به سکوی مجازی (شبیه‌سازی)</translation>
    </message>
    <message>
        <source>commissioning the virtual cell failed: %1</source>
        <translation>راه‌اندازی سلول کاری مجازی ناموفق بود: %1</translation>
    </message>
    <message>
        <source>The virtual rig could not be started: %1</source>
        <translation>سکوی مجازی راه‌اندازی نشد: %1</translation>
    </message>
    <message>
        <source>the virtual rig could not be started: %1</source>
        <translation>سکوی مجازی راه‌اندازی نشد: %1</translation>
    </message>
    <message>
        <source>Virtual rig (simulated) connected: waiting for the first camera frame…</source>
        <translation>سکوی مجازی (شبیه‌سازی) وصل شد: در انتظار اولین فریم دوربین…</translation>
    </message>
    <message>
        <source>press Start to run the cell</source>
        <translation>برای اجرای سلول کاری «شروع» را بزنید</translation>
    </message>
    <message>
        <source>The virtual rig is closed.</source>
        <translation>سکوی مجازی بسته شد.</translation>
    </message>
    <message>
        <source>the cell is closed</source>
        <translation>سلول کاری بسته شد</translation>
    </message>
    <message>
        <source>e-stop pressed: no cell is connected, nothing to stop</source>
        <translation>توقف اضطراری فشرده شد: هیچ سلول کاری وصل نیست، چیزی برای توقف نیست</translation>
    </message>
    <message>
        <source>e-stop pressed by the operator</source>
        <translation>توقف اضطراری توسط اپراتور فشرده شد</translation>
    </message>
    <message>
        <source>Last %1 (%2): %3</source>
        <translation>آخرین %1 (%2): %3</translation>
    </message>
    <message>
        <source>&lt;b&gt;Hardware&lt;/b&gt; — the cell runs on the drives, IO board and camera of the configuration (%1). The robot moves only after Start or a jog in manual operation. The e-stop button here is not a safety function: the hardware e-stop chain is.</source>
        <translation>&lt;b&gt;سخت‌افزار&lt;/b&gt; — سلول روی درایوها، بُرد ورودی/خروجی و دوربینِ پیکربندی (%1) کار می‌کند. ربات فقط پس از «شروع» یا حرکت دستی در حالت دستی حرکت می‌کند. دکمهٔ توقف اضطراری این‌جا یک عملکرد ایمنی نیست: زنجیرهٔ توقف اضطراری سخت‌افزاری است.</translation>
    </message>
    <message>
        <source>The hardware connects when this page is first shown.</source>
        <translation>سخت‌افزار هنگام نخستین نمایش این صفحه وصل می‌شود.</translation>
    </message>
    <message>
        <source>Connecting to the hardware…</source>
        <translation>در حال اتصال به سخت‌افزار…</translation>
    </message>
    <message>
        <source>connecting to the hardware</source>
        <translation>در حال اتصال به سخت‌افزار</translation>
    </message>
    <message>
        <source>The hardware cell could not be opened: %1</source>
        <translation>سلول سخت‌افزاری باز نشد: %1</translation>
    </message>
    <message>
        <source>the hardware cell could not be opened: %1</source>
        <translation>سلول سخت‌افزاری باز نشد: %1</translation>
    </message>
    <message>
        <source>%1. Production is not possible yet (manual operation is): %2</source>
        <translation>%1. تولید هنوز ممکن نیست (کار دستی ممکن است): %2</translation>
    </message>
    <message>
        <source>%1: waiting for the first camera frame…</source>
        <translation>%1: در انتظار نخستین فریم دوربین…</translation>
    </message>
    <message>
        <source>The hardware cell is closed: drives disabled, conveyor and valve off.</source>
        <translation>سلول سخت‌افزاری بسته شد: درایوها غیرفعال، نوار نقاله و شیر خاموش.</translation>
    </message>
</context>
<context>
    <name>deltapick::ui::CellSceneView</name>
    <message>
        <source>Robot and cell view</source>
        <translation>نمای ربات و سلول کاری</translation>
    </message>
</context>
<context>
    <name>deltapick::ui::CellStatusPanel</name>
    <message>
        <source>Devices</source>
        <translation>دستگاه‌ها</translation>
    </message>
    <message>
        <source>Drives</source>
        <translation>درایوها</translation>
    </message>
    <message>
        <source>IO board</source>
        <translation>برد IO</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>دوربین</translation>
    </message>
    <message>
        <source>Robot (measured)</source>
        <translation>ربات (اندازه‌گیری‌شده)</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <source>θ%1</source>
        <translation>θ%1</translation>
    </message>
    <message>
        <source>Tool speed (measured / set-point)</source>
        <translation>سرعت ابزار (اندازه‌گیری‌شده / مقدار مطلوب)</translation>
    </message>
    <message>
        <source>mm/s</source>
        <translation>mm/s</translation>
    </message>
    <message>
        <source>Conveyor</source>
        <translation>نوار نقاله</translation>
    </message>
    <message>
        <source>Set-point (applied / production) [mm/s]</source>
        <translation>مقدار مطلوب (اعمال‌شده / تولید) [mm/s]</translation>
    </message>
    <message>
        <source>Measured (encoder) [mm/s]</source>
        <translation>اندازه‌گیری‌شده (انکودر) [mm/s]</translation>
    </message>
    <message>
        <source>Production</source>
        <translation>تولید</translation>
    </message>
    <message>
        <source>Picked</source>
        <translation>برداشته‌شده</translation>
    </message>
    <message>
        <source>Missed</source>
        <translation>ازدست‌رفته</translation>
    </message>
    <message>
        <source>Missed by reason</source>
        <translation>ازدست‌رفته بر اساس علت</translation>
    </message>
    <message>
        <source>Picks / min (last minute)</source>
        <translation>برداشتن در دقیقه (دقیقه گذشته)</translation>
    </message>
    <message>
        <source>none</source>
        <translation>هیچ</translation>
    </message>
    <message>
        <source>picked %1, missed %2 (%3), %4 picks/min</source>
        <translation>برداشته‌شده %1، ازدست‌رفته %2 (%3)، %4 برداشتن در دقیقه</translation>
    </message>
</context>
<context>
    <name>deltapick::ui::ExplorerPanel</name>
    <message>
        <source>Platform model</source>
        <translation>مدل سکو</translation>
    </message>
    <message>
        <source>Target pose</source>
        <translation>وضعیت هدف</translation>
    </message>
    <message>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <source>z</source>
        <translation>z</translation>
    </message>
    <message>
        <source>φ</source>
        <translation>φ</translation>
    </message>
    <message>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <source>Tool centre point x in the base frame [mm]; x points towards arm 1</source>
        <translation>مختصه x نقطه مرکز ابزار در دستگاه پایه [mm]؛ x به سمت بازوی 1 است</translation>
    </message>
    <message>
        <source>Tool centre point y in the base frame [mm]</source>
        <translation>مختصه y نقطه مرکز ابزار در دستگاه پایه [mm]</translation>
    </message>
    <message>
        <source>Tool centre point z in the base frame [mm]; z is up, so working poses are negative</source>
        <translation>مختصه z نقطه مرکز ابزار در دستگاه پایه [mm]؛ z رو به بالاست، پس وضعیت‌های کاری منفی‌اند</translation>
    </message>
    <message>
        <source>Tool rotation φ about z [deg], counter-clockwise seen from above</source>
        <translation>چرخش ابزار φ حول z [deg]، پادساعتگرد از دید بالا</translation>
    </message>
    <message>
        <source>Home pose</source>
        <translation>وضعیت خانه</translation>
    </message>
    <message>
        <source>x = y = φ = 0, z in the middle of the reachable stretch of the z axis</source>
        <translation>x = y = φ = 0، z در میانه بازه دست‌یافتنی محور z</translation>
    </message>
    <message>
        <source>Base frame: origin at the centre of the motor plane, z up.</source>
        <translation>دستگاه پایه: مبدأ در مرکز صفحه موتورها، z رو به بالا.</translation>
    </message>
    <message>
        <source>Joint angles</source>
        <translation>زاویه‌های مفصل</translation>
    </message>
    <message>
        <source>θ%1</source>
        <translation>θ%1</translation>
    </message>
    <message>
        <source>0° = upper arm horizontal, pointing outwards; positive = elbow down.</source>
        <translation>0° = بازوی بالایی افقی و رو به بیرون؛ مثبت = آرنج رو به پایین.</translation>
    </message>
    <message>
        <source>Jacobian</source>
        <translation>ژاکوبین</translation>
    </message>
    <message>
        <source>Sine of the smallest upper-arm/forearm angle. 0 = serial singularity: an arm stretched or folded, the edge of the workspace.</source>
        <translation>سینوس کوچک‌ترین زاویه بین بازوی بالایی و ساعد. 0 = تکینگی سری: بازویی کشیده یا تاشده، لبه فضای کاری.</translation>
    </message>
    <message>
        <source>|det| of the normalised constraint matrix A. 0 = parallel singularity: the platform gains a free motion the motors cannot hold.</source>
        <translation>|det| ماتریس قید نرمال‌شده A. مقدار 0 = تکینگی موازی: سکو یک حرکت آزاد پیدا می‌کند که موتورها نمی‌توانند نگه دارند.</translation>
    </message>
    <message>
        <source>Largest joint rate per tool speed over all directions of motion, from J = B⁻¹A.</source>
        <translation>بیشترین نرخ مفصل به ازای سرعت ابزار در همه جهت‌های حرکت، از J = B⁻¹A.</translation>
    </message>
    <message>
        <source>Serial measure (0 = arm stretched/folded)</source>
        <translation>معیار سری (0 = بازو کشیده/تاشده)</translation>
    </message>
    <message>
        <source>Parallel measure (0 = platform free)</source>
        <translation>معیار موازی (0 = سکو آزاد)</translation>
    </message>
    <message>
        <source>Velocity gain [rad/m]</source>
        <translation>بهره سرعت [rad/m]</translation>
    </message>
    <message>
        <source>θ4 (rotary)</source>
        <translation>θ4 (دوار)</translation>
    </message>
    <message>
        <source>limits %1° … %2°</source>
        <translation>حدود %1° … %2°</translation>
    </message>
</context>
<context>
    <name>deltapick::ui::FormPage</name>
    <message>
        <source>not a finite number</source>
        <translation>عدد متناهی نیست</translation>
    </message>
    <message>
        <source>not a whole number</source>
        <translation>عدد صحیح نیست</translation>
    </message>
</context>
<context>
    <name>deltapick::ui::HsvTuningWidget</name>
    <message>
        <source>Hue min</source>
        <translation>کمینه فام (Hue)</translation>
    </message>
    <message>
        <source>Hue max</source>
        <translation>بیشینه فام (Hue)</translation>
    </message>
    <message>
        <source>Saturation min</source>
        <translation>کمینه اشباع</translation>
    </message>
    <message>
        <source>Saturation max</source>
        <translation>بیشینه اشباع</translation>
    </message>
    <message>
        <source>Value min</source>
        <translation>کمینه روشنایی (Value)</translation>
    </message>
    <message>
        <source>Value max</source>
        <translation>بیشینه روشنایی (Value)</translation>
    </message>
    <message>
        <source>Revert</source>
        <translation>بازگردانی</translation>
    </message>
    <message>
        <source>Save colour classes</source>
        <translation>ذخیره کلاس‌های رنگ</translation>
    </message>
    <message>
        <source>No camera frame yet</source>
        <translation>هنوز فریمی از دوربین نیامده</translation>
    </message>
</context>
<context>
    <name>deltapick::ui::JogAxisRow</name>
    <message>
        <source>Hold to turn joint %1 negative; in step mode, one click is one step</source>
        <translation>برای چرخاندن مفصل %1 در جهت منفی نگه دارید؛ در حالت گامی، هر کلیک یک گام است</translation>
    </message>
    <message>
        <source>Hold to move the tool in −%1; in step mode, one click is one step</source>
        <translation>برای حرکت ابزار در جهت −%1 نگه دارید؛ در حالت گامی، هر کلیک یک گام است</translation>
    </message>
    <message>
        <source>Hold to turn joint %1 positive; in step mode, one click is one step</source>
        <translation>برای چرخاندن مفصل %1 در جهت مثبت نگه دارید؛ در حالت گامی، هر کلیک یک گام است</translation>
    </message>
    <message>
        <source>Hold to move the tool in +%1; in step mode, one click is one step</source>
        <translation>برای حرکت ابزار در جهت +%1 نگه دارید؛ در حالت گامی، هر کلیک یک گام است</translation>
    </message>
    <message>
        <source>Joint %1 between its soft limits: amber near a limit, red at it</source>
        <translation>مفصل %1 بین حدود نرم‌افزاری خود: کهربایی نزدیک حد، قرمز روی حد</translation>
    </message>
    <message>
        <source>The tool along %1 between the workspace boundaries: amber near one, red at it</source>
        <translation>ابزار در امتداد %1 بین مرزهای فضای کاری: کهربایی نزدیک مرز، قرمز روی مرز</translation>
    </message>
    <message>
        <source>Position, then the distance to the lower and to the upper limit</source>
        <translation>موقعیت، سپس فاصله تا حد پایین و تا حد بالا</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>%1  (%2 / %3)</source>
        <translation>%1  (%2 / %3)</translation>
    </message>
    <message>
        <source>%1  outside the limits</source>
        <translation>%1  بیرون از حدود</translation>
    </message>
</context>
<context>
    <name>deltapick::ui::JogPanel</name>
    <message>
        <source>Enter manual</source>
        <translation>ورود به حالت دستی</translation>
    </message>
    <message>
        <source>Bring the drives and the IO board up for manual operation (cell stopped or paused)</source>
        <translation>درایوها و برد IO را برای کار دستی آماده کن (سلول کاری متوقف یا در مکث)</translation>
    </message>
    <message>
        <source>Cartesian (x, y, z, φ)</source>
        <translation>دکارتی (x, y, z, φ)</translation>
    </message>
    <message>
        <source>Joint (q1 … q4)</source>
        <translation>مفصلی (q1 … q4)</translation>
    </message>
    <message>
        <source>Jog the tool along the base frame&apos;s axes, or each joint on its own</source>
        <translation>جاگ (حرکت دستی) ابزار در امتداد محورهای دستگاه پایه، یا هر مفصل به‌تنهایی</translation>
    </message>
    <message>
        <source>Continuous: move while a button is held. A step: one click moves by that much</source>
        <translation>پیوسته: تا وقتی دکمه نگه داشته شده حرکت کن. یک گام: هر کلیک به همان اندازه جابه‌جا می‌کند</translation>
    </message>
    <message>
        <source>Speed override: 100 % is 100 mm/s along x, y, z, 0.5 rad/s for φ and for joints</source>
        <translation>بازنویسی سرعت: 100 % برابر 100 mm/s در امتداد x، y، z و 0.5 rad/s برای φ و مفصل‌ها است</translation>
    </message>
    <message>
        <source>Mode:</source>
        <translation>حالت:</translation>
    </message>
    <message>
        <source>Step:</source>
        <translation>گام:</translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation>سرعت:</translation>
    </message>
    <message>
        <source>Why the jog controls are enabled or not</source>
        <translation>چرا کنترل‌های جاگ فعال هستند یا نیستند</translation>
    </message>
    <message>
        <source>The cell&apos;s last answer to a manual command: limits reached, refusals, step results</source>
        <translation>آخرین پاسخ سلول کاری به یک فرمان دستی: رسیدن به حدود، ردها، نتایج گام</translation>
    </message>
    <message>
        <source>the cell was closed</source>
        <translation>سلول کاری بسته شد</translation>
    </message>
    <message>
        <source>Step %1%2 (%3)</source>
        <translation>گام %1%2 (%3)</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>متوقف</translation>
    </message>
    <message>
        <source>starting</source>
        <translation>در حال راه‌اندازی</translation>
    </message>
    <message>
        <source>running</source>
        <translation>در حال کار</translation>
    </message>
    <message>
        <source>pausing</source>
        <translation>در حال رفتن به مکث</translation>
    </message>
    <message>
        <source>paused</source>
        <translation>در مکث</translation>
    </message>
    <message>
        <source>stopping</source>
        <translation>در حال توقف</translation>
    </message>
    <message>
        <source>in fault</source>
        <translation>در خطا</translation>
    </message>
    <message>
        <source>emergency-stopped</source>
        <translation>در توقف اضطراری</translation>
    </message>
    <message>
        <source>in manual operation</source>
        <translation>در کار دستی</translation>
    </message>
    <message>
        <source>No cell: jog and manual controls need an open cell</source>
        <translation>بدون سلول کاری: جاگ و کنترل‌های دستی به یک سلول کاری باز نیاز دارند</translation>
    </message>
    <message>
        <source>No cell (%1): jog and manual controls need an open cell</source>
        <translation>بدون سلول کاری (%1): جاگ و کنترل‌های دستی به یک سلول کاری باز نیاز دارند</translation>
    </message>
    <message>
        <source>The cell is starting (%1); jog waits for manual operation</source>
        <translation>سلول کاری در حال راه‌اندازی است (%1)؛ جاگ منتظر کار دستی است</translation>
    </message>
    <message>
        <source>Jog needs manual operation; the cell is %1: press Enter manual</source>
        <translation>جاگ به کار دستی نیاز دارد؛ وضعیت سلول کاری: %1: «ورود به حالت دستی» را بزنید</translation>
    </message>
    <message>
        <source>Jog needs manual operation; the cell is %1: stop or pause it, then press Enter manual</source>
        <translation>جاگ به کار دستی نیاز دارد؛ وضعیت سلول کاری: %1: آن را متوقف کنید یا به مکث ببرید، سپس «ورود به حالت دستی» را بزنید</translation>
    </message>
    <message>
        <source>A step move is running</source>
        <translation>یک حرکت گامی در حال اجراست</translation>
    </message>
    <message>
        <source>Waiting for the robot&apos;s measured position</source>
        <translation>در انتظار موقعیت اندازه‌گیری‌شده ربات</translation>
    </message>
    <message>
        <source>Manual operation: hold a button to jog, or choose a step and click</source>
        <translation>کار دستی: برای جاگ یک دکمه را نگه دارید، یا یک گام انتخاب کنید و کلیک کنید</translation>
    </message>
    <message>
        <source>%1 %  (%2 rad/s)</source>
        <translation>%1 %  (%2 rad/s)</translation>
    </message>
    <message>
        <source>%1 %  (%2 mm/s, φ %3 rad/s)</source>
        <translation>%1 %  (%2 mm/s، φ %3 rad/s)</translation>
    </message>
</context>
<context>
    <name>deltapick::ui::MainWindow</name>
    <message>
        <source>Cell</source>
        <translation>سلول</translation>
    </message>
    <message>
        <source>Kinematics explorer</source>
        <translation>کاوشگر سینماتیک</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;فایل</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;خروج</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;نما</translation>
    </message>
    <message>
        <source>&amp;Cell</source>
        <translation>&amp;سلول</translation>
    </message>
    <message>
        <source>&amp;Kinematics explorer</source>
        <translation>&amp;کاوشگر سینماتیک</translation>
    </message>
    <message>
        <source>&amp;Home pose</source>
        <translation>&amp;وضعیت خانه</translation>
    </message>
    <message>
        <source>C&amp;ell</source>
        <translation>س&amp;لول کاری</translation>
    </message>
    <message>
        <source>&amp;Start</source>
        <translation>&amp;شروع</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>&amp;مکث</translation>
    </message>
    <message>
        <source>&amp;Resume</source>
        <translation>&amp;ادامه</translation>
    </message>
    <message>
        <source>S&amp;top</source>
        <translation>&amp;توقف</translation>
    </message>
    <message>
        <source>Re&amp;cover</source>
        <translation>&amp;بازیابی</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;راهنما</translation>
    </message>
    <message>
        <source>&amp;About DeltaPick</source>
        <translation>&amp;درباره DeltaPick</translation>
    </message>
    <message>
        <source>About DeltaPick</source>
        <translation>درباره DeltaPick</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>درباره &amp;Qt</translation>
    </message>
    <message>
        <source>&lt;h3&gt;DeltaPick %1&lt;/h3&gt;&lt;p&gt;Operator application for camera-guided 4-DOF delta picking robots.&lt;/p&gt;&lt;p&gt;The Cell page shows the live cell (on the simulated virtual rig while no hardware is configured): camera, devices, robot, conveyor and production. The Kinematics explorer page sets a target pose and shows the joint angles, the mechanism and the workspace computed live.&lt;/p&gt;&lt;p&gt;Built with Qt %2 (running on Qt %3).&lt;/p&gt;</source>
        <translation>&lt;h3&gt;DeltaPick %1&lt;/h3&gt;&lt;p&gt;برنامه اپراتور برای ربات‌های دلتای برداشتن ۴ درجه آزادی با هدایت دوربین.&lt;/p&gt;&lt;p&gt;صفحه «سلول» سلول کاری زنده را نشان می‌دهد (تا وقتی سخت‌افزاری پیکربندی نشده، روی سکوی مجازی شبیه‌سازی‌شده): دوربین، دستگاه‌ها، ربات، نوار نقاله و تولید. صفحه «کاوشگر سینماتیک» یک وضعیت هدف تعیین می‌کند و زاویه‌های مفصل، مکانیزم و فضای کاری را به‌صورت زنده محاسبه و نمایش می‌دهد.&lt;/p&gt;&lt;p&gt;ساخته‌شده با Qt %2 (در حال اجرا روی Qt %3).&lt;/p&gt;</translation>
    </message>
    <message>
        <source>the window could not be rendered</source>
        <translation>پنجره رندر نشد</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>نوشتن %1 ممکن نیست: %2</translation>
    </message>
    <message>
        <source>the virtual cell could not be opened: %1</source>
        <translation>سلول کاری مجازی باز نشد: %1</translation>
    </message>
    <message>
        <source>the cell did not reach running within 30 s (%1)</source>
        <translation>سلول کاری ظرف 30 s به وضعیت در حال کار نرسید (%1)</translation>
    </message>
    <message>
        <source>The configuration</source>
        <translation>پیکربندی</translation>
    </message>
    <message>
        <source>Configuration ignored</source>
        <translation>پیکربندی نادیده گرفته شد</translation>
    </message>
    <message>
        <source>%1 could not be used. DeltaPick runs with the documented defaults until it is fixed.</source>
        <translation>%1 قابل استفاده نبود. DeltaPick تا رفع آن با مقادیر پیش‌فرض مستند کار می‌کند.</translation>
    </message>
    <message>
        <source>Manual</source>
        <translation>دستی</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>نمودارها</translation>
    </message>
    <message>
        <source>Alarms</source>
        <translation>هشدارها</translation>
    </message>
    <message>
        <source>Jog the robot and teach points and programs (in manual operation)</source>
        <translation>جاگ ربات و آموزش نقطه‌ها و برنامه‌ها (در کار دستی)</translation>
    </message>
    <message>
        <source>Joint position, set-point, following error and velocity command, live</source>
        <translation>موقعیت مفصل، مقدار مطلوب، خطای تعقیب و فرمان سرعت، به‌صورت زنده</translation>
    </message>
    <message>
        <source>Alarms and events of the cell, with acknowledgement and history</source>
        <translation>هشدارها و رویدادهای سلول کاری، با تأیید و تاریخچه</translation>
    </message>
    <message>
        <source>Alarms (%1)</source>
        <translation>هشدارها (%1)</translation>
    </message>
    <message>
        <source>&amp;Settings…</source>
        <translation>&amp;تنظیمات…</translation>
    </message>
    <message>
        <source>&amp;Calibration…</source>
        <translation>&amp;کالیبراسیون…</translation>
    </message>
    <message>
        <source>&amp;Manual (jog and teach)</source>
        <translation>&amp;دستی (جاگ و آموزش نقطه)</translation>
    </message>
    <message>
        <source>&amp;Plots</source>
        <translation>&amp;نمودارها</translation>
    </message>
    <message>
        <source>&amp;Alarms</source>
        <translation>&amp;هشدارها</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;زبان</translation>
    </message>
    <message>
        <source>Calibration saved to %1; the cell is reopened with it.</source>
        <translation>کالیبراسیون در %1 ذخیره شد؛ سلول کاری با آن دوباره باز می‌شود.</translation>
    </message>
    <message>
        <source>Calibration saved to %1; it is used when the cell is next opened (stop it and restart DeltaPick).</source>
        <translation>کالیبراسیون در %1 ذخیره شد؛ دفعهٔ بعد که سلول کاری باز شود به کار می‌رود (آن را متوقف کنید و DeltaPick را دوباره اجرا کنید).</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>زبان</translation>
    </message>
    <message>
        <source>The language changes when DeltaPick is started again.</source>
        <translation>زبان با اجرای دوبارهٔ DeltaPick تغییر می‌کند.</translation>
    </message>
    <message>
        <source>Follow the system</source>
        <translation>پیروی از سیستم</translation>
    </message>
    <message>
        <source>Settings saved to %1. The virtual cell runs on its own simulated hardware and does not use them; colour changes made here apply to the open cell&apos;s camera at once.</source>
        <translation>تنظیمات در %1 ذخیره شد. سلول کاری مجازی روی سخت‌افزار شبیه‌سازی‌شدهٔ خود کار می‌کند و از آن‌ها استفاده نمی‌کند؛ تغییرات رنگ که این‌جا انجام شود بی‌درنگ روی دوربین سلول کاری باز اعمال می‌شود.</translation>
    </message>
    <message>
        <source>Settings saved to %1. Devices, drives, geometry and gains take effect when DeltaPick is restarted; colour changes apply to the open cell&apos;s camera at once.</source>
        <translation>تنظیمات در %1 ذخیره شد. دستگاه‌ها، درایوها، هندسه و بهره‌ها پس از راه‌اندازی دوبارهٔ DeltaPick اعمال می‌شوند؛ تغییرات رنگ بی‌درنگ روی دوربین سلولِ باز اعمال می‌شوند.</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>کالیبراسیون</translation>
    </message>
    <message>
        <source>The calibration wizard works on the virtual rig&apos;s camera only. This cell runs on hardware; its calibration store is %1 (steps and acceptance limits: docs/vision.md).</source>
        <translation>راهنمای کالیبراسیون فقط با دوربین سکوی مجازی کار می‌کند. این سلول روی سخت‌افزار کار می‌کند؛ انبارهٔ کالیبراسیون آن %1 است (گام‌ها و حدود پذیرش: docs/vision.md).</translation>
    </message>
</context>
<context>
    <name>deltapick::ui::ManualIoControls</name>
    <message>
        <source>Vacuum valve</source>
        <translation>شیر مکش (خلأ)</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>اعمال</translation>
    </message>
    <message>
        <source>Stop conveyor</source>
        <translation>توقف نوار نقاله</translation>
    </message>
    <message>
        <source>Open or close the suction cup&apos;s vacuum valve</source>
        <translation>شیر مکش بادکش را باز یا بسته کن</translation>
    </message>
    <message>
        <source> mm/s</source>
        <translation> mm/s</translation>
    </message>
    <message>
        <source>Conveyor belt speed to apply [mm/s]</source>
        <translation>سرعت نوار نقاله برای اعمال [mm/s]</translation>
    </message>
    <message>
        <source>Run the conveyor at the speed on the left</source>
        <translation>نوار نقاله را با سرعت سمت چپ به کار بینداز</translation>
    </message>
    <message>
        <source>Stop the conveyor</source>
        <translation>نوار نقاله را متوقف کن</translation>
    </message>
    <message>
        <source>Conveyor:</source>
        <translation>نوار نقاله:</translation>
    </message>
</context>
<context>
    <name>deltapick::ui::OperatorPages</name>
    <message>
        <source>the cell is closed</source>
        <translation>سلول کاری بسته شد</translation>
    </message>
</context>
<context>
    <name>deltapick::ui::PlotChart</name>
    <message>
        <source>time [s]</source>
        <translation>زمان [s]</translation>
    </message>
</context>
<context>
    <name>deltapick::ui::PointTableModel</name>
    <message>
        <source>no point selected</source>
        <translation>هیچ نقطه‌ای انتخاب نشده</translation>
    </message>
    <message>
        <source>no robot attached</source>
        <translation>هیچ رباتی متصل نیست</translation>
    </message>
    <message>
        <source>reachable</source>
        <translation>دست‌یافتنی</translation>
    </message>
    <message>
        <source>not reachable: %1</source>
        <translation>دست‌یافتنی نیست: %1</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>نام</translation>
    </message>
    <message>
        <source>x [mm]</source>
        <translation>x [mm]</translation>
    </message>
    <message>
        <source>y [mm]</source>
        <translation>y [mm]</translation>
    </message>
    <message>
        <source>z [mm]</source>
        <translation>z [mm]</translation>
    </message>
    <message>
        <source>φ [°]</source>
        <translation>φ [°]</translation>
    </message>
    <message>
        <source>Reach</source>
        <translation>دسترسی</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>یادداشت</translation>
    </message>
    <message>
        <source>%1 = %2: must be a number</source>
        <translation>%1 = %2: باید عدد باشد</translation>
    </message>
</context>
<context>
    <name>deltapick::ui::ProgramPanel</name>
    <message>
        <source>New program</source>
        <translation>برنامه جدید</translation>
    </message>
    <message>
        <source>Delete program</source>
        <translation>حذف برنامه</translation>
    </message>
    <message>
        <source>Add step</source>
        <translation>افزودن گام</translation>
    </message>
    <message>
        <source>Remove step</source>
        <translation>حذف گام</translation>
    </message>
    <message>
        <source>Up</source>
        <translation>بالا</translation>
    </message>
    <message>
        <source>Down</source>
        <translation>پایین</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>اجرا</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>گام</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>توقف</translation>
    </message>
    <message>
        <source>Programs</source>
        <translation>برنامه‌ها</translation>
    </message>
    <message>
        <source>Program %1: step %2 of %3</source>
        <translation>برنامه %1: گام %2 از %3</translation>
    </message>
    <message>
        <source>Program %1 paused before step %2</source>
        <translation>برنامه %1 پیش از گام %2 به مکث رفت</translation>
    </message>
    <message>
        <source>Completed: %1</source>
        <translation>کامل شد: %1</translation>
    </message>
    <message>
        <source>Ended: %1</source>
        <translation>پایان یافت: %1</translation>
    </message>
    <message>
        <source>Record a point before adding a move</source>
        <translation>پیش از افزودن حرکت، یک نقطه ثبت کنید</translation>
    </message>
    <message>
        <source>Select a program</source>
        <translation>یک برنامه انتخاب کنید</translation>
    </message>
</context>
<context>
    <name>deltapick::ui::RobotView</name>
    <message>
        <source>Robot view</source>
        <translation>نمای ربات</translation>
    </message>
</context>
<context>
    <name>deltapick::ui::SettingsDialog</name>
    <message>
        <source>Settings</source>
        <translation>تنظیمات</translation>
    </message>
    <message>
        <source>Drive bus</source>
        <translation>باس درایو</translation>
    </message>
    <message>
        <source>Geometry</source>
        <translation>هندسه</translation>
    </message>
    <message>
        <source>Drive train</source>
        <translation>انتقال قدرت</translation>
    </message>
    <message>
        <source>Gains</source>
        <translation>بهره‌ها</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>دوربین</translation>
    </message>
    <message>
        <source>Colour classes not loaded from %1: %2</source>
        <translation>کلاس‌های رنگ از %1 بارگذاری نشدند: %2</translation>
    </message>
    <message>
        <source>Colour classes</source>
        <translation>کلاس‌های رنگ</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>ذخیره نشد: %1</translation>
    </message>
</context>
<context>
    <name>deltapick::ui::StepTableModel</name>
    <message>
        <source>Move</source>
        <translation>حرکت</translation>
    </message>
    <message>
        <source>Vacuum</source>
        <translation>مکش</translation>
    </message>
    <message>
        <source>Wait</source>
        <translation>انتظار</translation>
    </message>
    <message>
        <source>Conveyor</source>
        <translation>نوار نقاله</translation>
    </message>
    <message>
        <source>on</source>
        <translation>روشن</translation>
    </message>
    <message>
        <source>off</source>
        <translation>خاموش</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1 m/s</source>
        <translation>%1 m/s</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>گام</translation>
    </message>
    <message>
        <source>Point / value</source>
        <translation>نقطه / مقدار</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>سرعت</translation>
    </message>
    <message>
        <source>Step %1: %2 is not a number</source>
        <translation>گام %1: %2 عدد نیست</translation>
    </message>
</context>
<context>
    <name>deltapick::ui::TeachEditor</name>
    <message>
        <source>%1 refused: %2</source>
        <translation>%1 رد شد: %2</translation>
    </message>
    <message>
        <source>Record point %1</source>
        <translation>ثبت نقطه %1</translation>
    </message>
    <message>
        <source>Delete refused: no point in row %1</source>
        <translation>حذف رد شد: در ردیف %1 نقطه‌ای نیست</translation>
    </message>
    <message>
        <source>Point %1 is used by program %2, step %3: not deleted</source>
        <translation>نقطه %1 در برنامه %2، گام %3 استفاده شده است: حذف نشد</translation>
    </message>
    <message>
        <source>Delete point %1</source>
        <translation>حذف نقطه %1</translation>
    </message>
    <message>
        <source>Move point %1</source>
        <translation>جابه‌جایی نقطه %1</translation>
    </message>
    <message>
        <source>Edit refused: no point in row %1</source>
        <translation>ویرایش رد شد: در ردیف %1 نقطه‌ای نیست</translation>
    </message>
    <message>
        <source>Edit point %1</source>
        <translation>ویرایش نقطه %1</translation>
    </message>
    <message>
        <source>Rename point %1 to %2</source>
        <translation>تغییر نام نقطه %1 به %2</translation>
    </message>
    <message>
        <source>Program %1</source>
        <translation>برنامه %1</translation>
    </message>
    <message>
        <source>New program %1</source>
        <translation>برنامه جدید %1</translation>
    </message>
    <message>
        <source>Edit refused: no program %1</source>
        <translation>ویرایش رد شد: برنامه %1 وجود ندارد</translation>
    </message>
    <message>
        <source>Delete program %1</source>
        <translation>حذف برنامه %1</translation>
    </message>
    <message>
        <source>Rename program %1 to %2</source>
        <translation>تغییر نام برنامه %1 به %2</translation>
    </message>
    <message>
        <source>Add step: %1</source>
        <translation>افزودن گام: %1</translation>
    </message>
    <message>
        <source>Delete refused: no step %1</source>
        <translation>حذف رد شد: گام %1 وجود ندارد</translation>
    </message>
    <message>
        <source>Delete step: %1</source>
        <translation>حذف گام: %1</translation>
    </message>
    <message>
        <source>Move step: %1</source>
        <translation>جابه‌جایی گام: %1</translation>
    </message>
    <message>
        <source>Edit refused: no step %1</source>
        <translation>ویرایش رد شد: گام %1 وجود ندارد</translation>
    </message>
    <message>
        <source>Edit step: %1</source>
        <translation>ویرایش گام: %1</translation>
    </message>
</context>
<context>
    <name>deltapick::ui::TeachPanel</name>
    <message>
        <source>Record</source>
        <translation>ثبت</translation>
    </message>
    <message>
        <source>Add the robot&apos;s measured pose as a new point</source>
        <translation>وضعیت اندازه‌گیری‌شده ربات را به‌عنوان نقطه جدید اضافه کن</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>حذف</translation>
    </message>
    <message>
        <source>Up</source>
        <translation>بالا</translation>
    </message>
    <message>
        <source>Down</source>
        <translation>پایین</translation>
    </message>
    <message>
        <source>Go to</source>
        <translation>برو به</translation>
    </message>
    <message>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <source>Go-to speed, percent of the robot&apos;s limits</source>
        <translation>سرعت رفتن به نقطه، درصدی از حدود ربات</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>واگرد</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>ازنو</translation>
    </message>
    <message>
        <source>Save…</source>
        <translation>ذخیره…</translation>
    </message>
    <message>
        <source>Load…</source>
        <translation>بارگذاری…</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>نقطه‌ها</translation>
    </message>
    <message>
        <source>Programs</source>
        <translation>برنامه‌ها</translation>
    </message>
    <message>
        <source>Last edit: %1</source>
        <translation>آخرین ویرایش: %1</translation>
    </message>
    <message>
        <source>Nothing to undo</source>
        <translation>چیزی برای واگرد نیست</translation>
    </message>
    <message>
        <source>Reached %1</source>
        <translation>به %1 رسید</translation>
    </message>
    <message>
        <source>Go to %1 failed: %2</source>
        <translation>رفتن به %1 ناموفق بود: %2</translation>
    </message>
    <message>
        <source>No cell attached</source>
        <translation>هیچ سلول کاری متصل نیست</translation>
    </message>
    <message>
        <source>Programs run in manual operation only (now %1)</source>
        <translation>برنامه‌ها فقط در کار دستی اجرا می‌شوند (اکنون %1)</translation>
    </message>
    <message>
        <source>No measured pose yet: nothing recorded</source>
        <translation>هنوز وضعیت اندازه‌گیری‌شده‌ای نیست: چیزی ثبت نشد</translation>
    </message>
    <message>
        <source>Go to needs manual operation (now %1)</source>
        <translation>رفتن به نقطه به کار دستی نیاز دارد (اکنون %1)</translation>
    </message>
    <message>
        <source>A program is running</source>
        <translation>یک برنامه در حال اجراست</translation>
    </message>
    <message>
        <source>Go to %1 refused: %2</source>
        <translation>رفتن به %1 رد شد: %2</translation>
    </message>
    <message>
        <source>Going to %1…</source>
        <translation>در حال رفتن به %1…</translation>
    </message>
    <message>
        <source>Select a point to preview the move</source>
        <translation>برای پیش‌نمایش حرکت یک نقطه انتخاب کنید</translation>
    </message>
    <message>
        <source>%1 mm, Δφ %2° from here</source>
        <translation>%1 mm، Δφ %2° از اینجا</translation>
    </message>
    <message>
        <source>distance unknown (no measured pose)</source>
        <translation>فاصله نامعلوم (وضعیت اندازه‌گیری‌شده‌ای نیست)</translation>
    </message>
    <message>
        <source>%1: %2; %3</source>
        <translation>%1: %2؛ %3</translation>
    </message>
    <message>
        <source>reachable</source>
        <translation>دست‌یافتنی</translation>
    </message>
    <message>
        <source>not reachable: %1</source>
        <translation>دست‌یافتنی نیست: %1</translation>
    </message>
    <message>
        <source>Move the robot to the selected point</source>
        <translation>ربات را به نقطه انتخاب‌شده ببر</translation>
    </message>
    <message>
        <source>Needs the cell in manual operation</source>
        <translation>سلول کاری باید در کار دستی باشد</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 ذخیره شد</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>ذخیره نشد: %1</translation>
    </message>
    <message>
        <source>Not loaded: %1</source>
        <translation>بارگذاری نشد: %1</translation>
    </message>
    <message>
        <source>Load %1</source>
        <translation>بارگذاری %1</translation>
    </message>
    <message>
        <source>Loaded %1</source>
        <translation>%1 بارگذاری شد</translation>
    </message>
    <message>
        <source>Loaded %1 (%2)</source>
        <translation>%1 بارگذاری شد (%2)</translation>
    </message>
    <message>
        <source>Save teach file</source>
        <translation>ذخیره فایل آموزش نقطه</translation>
    </message>
    <message>
        <source>Teach files (*.json)</source>
        <translation>فایل‌های آموزش نقطه (*.json)</translation>
    </message>
    <message>
        <source>Load teach file</source>
        <translation>بارگذاری فایل آموزش نقطه</translation>
    </message>
</context>
<context>
    <name>deltapick::ui::TelemetryPlotPanel</name>
    <message>
        <source>No telemetry source: the motion controller is not running, so there is nothing to plot.</source>
        <translation>منبع تله‌متری نیست: کنترل‌کننده حرکت در حال اجرا نیست، پس چیزی برای رسم نیست.</translation>
    </message>
    <message>
        <source>All joints</source>
        <translation>همه مفصل‌ها</translation>
    </message>
    <message>
        <source>Joint %1</source>
        <translation>مفصل %1</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>مکث</translation>
    </message>
    <message>
        <source>Freeze the plots; the controller keeps recording and Resume catches up.</source>
        <translation>نمودارها را ثابت کن؛ کنترل‌کننده به ثبت ادامه می‌دهد و «ادامه» عقب‌ماندگی را جبران می‌کند.</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>خروجی CSV…</translation>
    </message>
    <message>
        <source>Save the samples of the visible window as CSV.</source>
        <translation>نمونه‌های پنجره قابل مشاهده را به صورت CSV ذخیره کن.</translation>
    </message>
    <message>
        <source>Export PNG…</source>
        <translation>خروجی PNG…</translation>
    </message>
    <message>
        <source>Save an image of the plots.</source>
        <translation>تصویری از نمودارها ذخیره کن.</translation>
    </message>
    <message>
        <source>Joint:</source>
        <translation>مفصل:</translation>
    </message>
    <message>
        <source>Window:</source>
        <translation>پنجره:</translation>
    </message>
    <message>
        <source>Joint position and set-point</source>
        <translation>موقعیت مفصل و مقدار مطلوب</translation>
    </message>
    <message>
        <source>joint angle [rad]</source>
        <translation>زاویه مفصل [rad]</translation>
    </message>
    <message>
        <source>Following error q_d − q</source>
        <translation>خطای تعقیب q_d − q</translation>
    </message>
    <message>
        <source>following error [mrad]</source>
        <translation>خطای تعقیب [mrad]</translation>
    </message>
    <message>
        <source>Velocity command</source>
        <translation>فرمان سرعت</translation>
    </message>
    <message>
        <source>velocity command [rad/s]</source>
        <translation>فرمان سرعت [rad/s]</translation>
    </message>
    <message>
        <source>q%1 measured</source>
        <translation>q%1 اندازه‌گیری‌شده</translation>
    </message>
    <message>
        <source>q_d%1 set-point</source>
        <translation>q_d%1 مقدار مطلوب</translation>
    </message>
    <message>
        <source>e%1</source>
        <translation>e%1</translation>
    </message>
    <message>
        <source>ω%1 command</source>
        <translation>ω%1 فرمان</translation>
    </message>
    <message>
        <source>Motor torque: not measured. The drives&apos; current is not read, so no torque curve is shown.</source>
        <translation>گشتاور موتور: اندازه‌گیری نمی‌شود. جریان درایوها خوانده نمی‌شود، بنابراین منحنی گشتاوری نشان داده نمی‌شود.</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>ادامه</translation>
    </message>
    <message>
        <source>cannot save %1: the plots could not be drawn</source>
        <translation>ذخیره %1 ممکن نیست: نمودارها رسم نشدند</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>نوشتن %1 ممکن نیست: %2</translation>
    </message>
    <message>
        <source>cannot save %1: %2</source>
        <translation>ذخیره %1 ممکن نیست: %2</translation>
    </message>
    <message>
        <source>Export telemetry as CSV</source>
        <translation>خروجی تله‌متری به صورت CSV</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>فایل‌های CSV (*.csv)</translation>
    </message>
    <message numerus="yes">
        <source>Saved %n sample(s) to %1.</source>
        <translation>
            <numerusform>%n نمونه در %1 ذخیره شد.</numerusform>
        </translation>
    </message>
    <message>
        <source>Export plots as PNG</source>
        <translation>خروجی نمودارها به صورت PNG</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>تصاویر PNG (*.png)</translation>
    </message>
    <message>
        <source>Saved the plots to %1.</source>
        <translation>نمودارها در %1 ذخیره شدند.</translation>
    </message>
</context>
</TS>
