// The window's languages: the choice resolves against the system locale, the Persian translation
// loads from the build's resources and turns the layout right to left, and English restores both.
#include "ui/i18n/language.h"

#include <QApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QSettings>
#include <QStandardPaths>
#include <QTest>

using deltapick::ui::Language;

class TestLanguage : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void resolve_followsTheSystemUnlessChosen()
    {
        QCOMPARE(Language::resolve(QStringLiteral("system"), QLocale(QStringLiteral("fa_IR"))), QStringLiteral("fa"));
        QCOMPARE(Language::resolve(QStringLiteral("system"), QLocale(QStringLiteral("de_DE"))), QStringLiteral("en"));
        QCOMPARE(Language::resolve(QStringLiteral("en"), QLocale(QStringLiteral("fa_IR"))), QStringLiteral("en"));
        QCOMPARE(Language::resolve(QStringLiteral("fa"), QLocale(QStringLiteral("en_US"))), QStringLiteral("fa"));
        QCOMPARE(Language::resolve(QStringLiteral("klingon"), QLocale(QStringLiteral("en_US"))), QStringLiteral("en"));
    }

    void store_acceptsOnlyShippedChoices()
    {
        QVERIFY(Language::store(QStringLiteral("fa")));
        QCOMPARE(Language::stored(), QStringLiteral("fa"));
        QVERIFY(!Language::store(QStringLiteral("xx")));
        QCOMPARE(Language::stored(), QStringLiteral("fa"));
        QSettings().setValue(QStringLiteral("ui/language"), QStringLiteral("garbage"));
        QCOMPARE(Language::stored(), QStringLiteral("system"));
        QVERIFY(Language::store(QStringLiteral("system")));
    }

    void persian_translatesTheWindow_andLaysItOutRightToLeft()
    {
        Language language;
        QCOMPARE(language.apply(QStringLiteral("fa")), QString());
        QCOMPARE(language.current(), QStringLiteral("fa"));
        QCOMPARE(QGuiApplication::layoutDirection(), Qt::RightToLeft);
        // Strings of the main window and the cell controls come out in Persian.
        const QString cell = QCoreApplication::translate("deltapick::ui::MainWindow", "Cell");
        QVERIFY2(cell != QLatin1String("Cell") && !cell.isEmpty(), qPrintable(cell));
        QVERIFY(cell.front().script() == QChar::Script_Arabic);

        QWidget w;
        auto *layout = new QHBoxLayout(&w);
        auto *first = new QLabel(QStringLiteral("1"));
        auto *second = new QLabel(QStringLiteral("2"));
        layout->addWidget(first);
        layout->addWidget(second);
        w.resize(300, 40);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY2(first->x() > second->x(), "the first widget of a row must sit on the right");

        language.clear();
        QCOMPARE(QGuiApplication::layoutDirection(), Qt::LeftToRight);
        QCOMPARE(QCoreApplication::translate("deltapick::ui::MainWindow", "Cell"), QStringLiteral("Cell"));
    }

    void unknownLanguage_staysEnglish()
    {
        Language language;
        const QString why = language.apply(QStringLiteral("xx"));
        QVERIFY(why.contains(QLatin1String("not shipped")));
        QCOMPARE(language.current(), QStringLiteral("en"));
        QCOMPARE(QGuiApplication::layoutDirection(), Qt::LeftToRight);
    }
};

QTEST_MAIN(TestLanguage)
#include "test_language.moc"
