// GardasoftStrobe and its protocol against fixed bytes from devices.md section 4 and a loopback fake.
#include <QtTest>

#include <chrono>
#include <random>

#include "devices/net/tcp_socket.h"
#include "devices/strobe/gardasoft_protocol.h"
#include "devices/strobe/gardasoft_strobe.h"
#include "tests/devices/fake_gardasoft.h"

using namespace specscan;
using namespace specscan::devices;
namespace gs = specscan::devices::gardasoft;
using specscan::tests::FakeGardasoft;

namespace {
GardasoftOptions optionsFor(const FakeGardasoft& fake) {
  GardasoftOptions o;
  o.host = "127.0.0.1";
  o.port = fake.port();
  o.replyTimeoutS = 0.3;
  o.connectTimeoutS = 1.0;
  return o;
}
double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}
}  // namespace

class TstGardasoftStrobe : public QObject {
  Q_OBJECT
 private slots:
  void commandBytes() {
    QCOMPARE(gs::formatVersionQuery(), std::string("VR"));
    QCOMPARE(gs::formatContinuous(1, 50.0), std::string("RS1,50"));
    QCOMPARE(gs::formatContinuous(2, 0.0), std::string("RS2,0"));
    QCOMPARE(gs::formatPulse(1, 50e-6, 20e-6, 80.0), std::string("RT1,0.05,0.02,80"));
    QCOMPARE(gs::formatPulse(3, 1e-3, 1e-3, 12.5), std::string("RT3,1,1,12.5"));
    QCOMPARE(gs::formatTrigger(1), std::string("TR1"));
    QCOMPARE(gs::formatStatus(1), std::string("ST1"));
    QCOMPARE(gs::formatGetError(), std::string("GR"));
    QCOMPARE(gs::formatEvents(true), std::string("GT1"));
    QCOMPARE(gs::formatTriggerInput(1, 2), std::string("RP1,2"));
    QCOMPARE(gs::formatNumber(0.0000004), std::string("0"));
    QCOMPARE(gs::kTcpPort, 30313);
  }

  void parseReplies() {
    auto ok = gs::parseReply("GR\n\r>", "GR");
    QVERIFY(ok.ok());
    QVERIFY(ok->lines.empty() && ok->errors.empty());
    auto glued = gs::parseReply("GRErr 21\n\r>", "GR");
    QVERIFY(glued.ok());
    QCOMPARE(glued->errors.size(), std::size_t(1));
    QCOMPARE(glued->errors[0], 21);
    auto err5 = gs::parseReply("RT1,0.05,0,80\n\rErr 5\n\r>", "RT1,0.05,0,80");
    QVERIFY(err5.ok());
    QCOMPARE(err5->errors.at(0), 5);
    auto vr = gs::parseReply("Evt1,130\n\rVR\n\rRT420-20 (HW02) V031\n\r>", "VR");
    QVERIFY(vr.ok());
    QCOMPARE(vr->events.size(), std::size_t(1));
    QCOMPARE(vr->events[0].code, 130);
    QCOMPARE(vr->lines.at(0), std::string("RT420-20 (HW02) V031"));
    auto noEcho = gs::parseReply("Err5\r\n>", "RS1,50");
    QVERIFY(noEcho.ok());
    QCOMPARE(noEcho->errors.at(0), 5);
    // Malformed: clear errors, no crash.
    QCOMPARE(gs::parseReply("RS1,50\n\r", "RS1,50").error().code, core::ErrorCode::kCorruptData);  // partial
    QCOMPARE(gs::parseReply("", "GR").error().code, core::ErrorCode::kCorruptData);
    QCOMPARE(gs::parseReply("GR\n\rErr x\n\r>", "GR").error().code, core::ErrorCode::kCorruptData);
    QCOMPARE(gs::parseReply("Evt1\n\r>", "GR").error().code, core::ErrorCode::kCorruptData);
    QCOMPARE(gs::parseReply(std::string("GR\x01\xff>", 5), "GR").error().code, core::ErrorCode::kCorruptData);
    QCOMPARE(gs::parseReply(std::string(5000, 'A') + ">", "GR").error().code,
             core::ErrorCode::kLimitExceeded);
  }

  void parseVersionAndStatus() {
    auto v = gs::parseVersion("RT420-20 (HW02) V031");
    QVERIFY(v.ok());
    QCOMPARE(v->model, std::string("RT420-20"));
    QCOMPARE(v->hardware, std::string("HW02"));
    QCOMPARE(v->firmware, std::string("V031"));
    QCOMPARE(v->dialect, gs::Dialect::kRt);
    QCOMPARE(gs::parseVersion("PP600F V12")->dialect, gs::Dialect::kPp600);
    QCOMPARE(gs::parseVersion("hello")->dialect, gs::Dialect::kUnknown);
    QVERIFY(!gs::parseVersion("").ok());

    auto st =
        gs::parseChannelStatus("CH1,MD0,S 50.0, 0.0,DL1.000ms,PU1.000ms,RT 0.0us,IP1,FL0,CS0.000A,RA0.000A");
    QVERIFY2(st.ok(), st.ok() ? "" : st.error().message.c_str());
    QCOMPARE(st->channel, 1);
    QCOMPARE(st->mode, 0);
    QCOMPARE(st->brightnessPercent, 50.0);
    QVERIFY(std::abs(st->delayS - 1e-3) < 1e-12);
    QVERIFY(std::abs(st->pulseWidthS - 1e-3) < 1e-12);
    QCOMPARE(st->triggerInput, 1);
    auto us = gs::parseChannelStatus("CH2,MD1,S100,PU50us,CS250mA");
    QVERIFY(us.ok());
    QVERIFY(std::abs(us->pulseWidthS - 50e-6) < 1e-12);
    QVERIFY(std::abs(us->currentA - 0.25) < 1e-12);
    QCOMPARE(gs::parseChannelStatus("MD0,S 50").error().code, core::ErrorCode::kCorruptData);
    QCOMPARE(gs::parseChannelStatus("CH1,MD9").error().code, core::ErrorCode::kCorruptData);
    QCOMPARE(gs::parseChannelStatus("CH1,MD0,DL1.0parsecs").error().code, core::ErrorCode::kCorruptData);
    QCOMPARE(gs::findChannelStatus({"CH1,MD0"}, 2).error().code, core::ErrorCode::kNotFound);
  }

  void errorTable() {
    QCOMPARE(gs::errorInfo(5).severity, gs::ErrorSeverity::kWarning);
    QCOMPARE(gs::errorInfo(5).meaning, std::string("value clamped"));
    for (int c : {1, 2, 3, 4}) QCOMPARE(gs::errorInfo(c).severity, gs::ErrorSeverity::kRejected);
    for (int c : {40, 41, 44, 45, 46, 47}) {
      QCOMPARE(gs::errorInfo(c).severity, gs::ErrorSeverity::kFatal);
      QVERIFY(!gs::errorInfo(c).nextStep.empty());
    }
    QCOMPARE(gs::errorInfo(99).severity, gs::ErrorSeverity::kError);
  }

  void fuzzReplyParser() {
    std::mt19937 rng(20240607);
    const std::string alphabet = "ErrEvtCHMDST0123456789,;> \r\n.\x01\xff";
    for (int i = 0; i < 2000; ++i) {
      std::string s(rng() % 200, '\0');
      for (char& c : s) c = (rng() % 2) ? alphabet[rng() % alphabet.size()] : static_cast<char>(rng() % 256);
      if (rng() % 2) s += '>';
      auto r = gs::parseReply(s, "ST1");
      if (r) {
        for (const auto& line : r->lines) (void)gs::parseChannelStatus(line);
      } else {
        QVERIFY(!r.error().message.empty());
      }
      (void)gs::parseVersion(s);
      (void)gs::parseChannelStatus(s);
    }
  }

  void tcpSocketBasics() {
    devices::net::TcpSocket s;
    QVERIFY(!s.isOpen());
    QCOMPARE(s.connect("127.0.0.1", 0, 1.0).error().code, core::ErrorCode::kInvalidArgument);
    FakeGardasoft fake;
    QVERIFY(s.connect("127.0.0.1", fake.port(), 1.0).ok());
    QVERIFY(s.sendAll("VR\r", 1.0).ok());
    auto line = s.readLine(1.0);
    QVERIFY(line.ok());
    QCOMPARE(*line, std::string("VR"));
    auto rest = s.readUntil(">", 1.0);
    QVERIFY(rest.ok());
    QCOMPARE(*rest, std::string("\rRT420-20 (HW02) V031\n\r>"));
    const auto t0 = std::chrono::steady_clock::now();
    QCOMPARE(s.readLine(0.2).error().code, core::ErrorCode::kTimeout);
    QVERIFY(secondsSince(t0) < 0.5);
    QVERIFY(s.sendAll("VR\r", 1.0).ok());
    QCOMPARE(s.readLine(1.0, 1, '>').error().code, core::ErrorCode::kLimitExceeded);
    s.close();
    QVERIFY(!s.isOpen());
  }

  void connectAndConfigure() {
    FakeGardasoft fake;
    GardasoftStrobe strobe(optionsFor(fake));
    QCOMPARE(strobe.driver(), std::string("gardasoft"));
    QVERIFY(!strobe.isSimulated());
    QVERIFY(!strobe.setEnabled(true).ok());  // not connected
    auto c = strobe.connect();
    QVERIFY2(c.ok(), c.ok() ? "" : c.error().toString().c_str());
    QCOMPARE(strobe.status().state, ConnectionState::kConnected);
    QCOMPARE(strobe.version().model, std::string("RT420-20"));
    QCOMPARE(fake.received(), (std::vector<std::string>{"VR", "GT1", "GR", "RS1,0"}));
    QCOMPARE(strobe.lightFraction(0.0, 1e-4), 0.0);

    fake.clearReceived();
    StrobeConfig cfg;
    cfg.mode = StrobeMode::kPulse;
    cfg.brightnessPercent = 80.0;
    cfg.pulseWidthS = 50e-6;
    cfg.triggerSource = StrobeTriggerSource::kCameraLine;
    QVERIFY(strobe.configure(cfg).ok());
    QVERIFY(fake.received().empty());  // stored until enabled
    QVERIFY(strobe.setEnabled(true).ok());
    QCOMPARE(fake.received(), (std::vector<std::string>{"RP1,1", "RT1,0.05,0.02,80"}));
    QVERIFY(strobe.health().lit);
    QVERIFY(std::abs(strobe.lightFraction(0.0, 100e-6) - 0.4) < 1e-9);

    auto st = strobe.pollStatus();
    QVERIFY2(st.ok(), st.ok() ? "" : st.error().toString().c_str());
    QCOMPARE(st->mode, 1);
    QVERIFY(std::abs(st->pulseWidthS - 50e-6) < 1e-9);
    QCOMPARE(st->brightnessPercent, 80.0);

    fake.clearReceived();
    cfg.mode = StrobeMode::kContinuous;
    cfg.brightnessPercent = 40.0;
    QVERIFY(strobe.configure(cfg).ok());
    QCOMPARE(fake.received(), (std::vector<std::string>{"RS1,40"}));
    QCOMPARE(strobe.lightFraction(0.0, 1e-4), 0.4);

    cfg.brightnessPercent = 0.0;
    QCOMPARE(strobe.configure(cfg).error().code, core::ErrorCode::kInvalidArgument);

    fake.clearReceived();
    cfg = {};
    cfg.mode = StrobeMode::kPulse;
    cfg.triggerSource = StrobeTriggerSource::kSoftware;
    QVERIFY(strobe.configure(cfg).ok());
    QVERIFY(strobe.trigger(1.0).ok());
    QCOMPARE(fake.triggers(), 1);
    QCOMPARE(fake.received().back(), std::string("TR1"));
    QVERIFY(strobe.lightFraction(1.0, 50e-6) > 0.99);
    QCOMPARE(strobe.lightFraction(2.0, 50e-6), 0.0);

    QVERIFY(strobe.setEnabled(false).ok());
    QCOMPARE(fake.received().back(), std::string("RS1,0"));
    strobe.disconnect();
    QCOMPARE(strobe.status().state, ConnectionState::kDisconnected);
  }

  void err5IsWarning() {
    FakeGardasoft fake;
    GardasoftOptions o = optionsFor(fake);
    o.pulseDelayS = 0.0;  // the fake clamps it to 0.02 ms with Err 5, as the manual describes
    GardasoftStrobe strobe(o);
    QVERIFY(strobe.connect().ok());
    StrobeConfig cfg;
    cfg.mode = StrobeMode::kPulse;
    QVERIFY(strobe.configure(cfg).ok());
    auto r = strobe.setEnabled(true);
    QVERIFY2(r.ok(), r.ok() ? "" : r.error().toString().c_str());
    QCOMPARE(strobe.status().state, ConnectionState::kConnected);
    QCOMPARE(strobe.health().warnings.size(), std::size_t(1));
    QVERIFY(QString::fromStdString(strobe.health().warnings[0]).contains("value clamped"));
    QVERIFY(strobe.health().errors.empty());
    QVERIFY(strobe.health().lit);
  }

  void everyErrorReply() {
    FakeGardasoft fake;
    GardasoftStrobe strobe(optionsFor(fake));
    for (int code : {1, 2, 3, 4, 5, 8, 9, 12, 19, 20, 21, 22, 23, 27, 40, 41, 44, 45, 46, 47, 99}) {
      QVERIFY(strobe.connect().ok());
      fake.script("RS1,", FakeGardasoft::Action::kErr, code);
      auto r = strobe.setEnabled(true);
      const gs::ErrorInfo info = gs::errorInfo(code);
      const QByteArray tag = QByteArray("Err ") + QByteArray::number(code);
      switch (info.severity) {
        case gs::ErrorSeverity::kWarning:
          QVERIFY2(r.ok(), tag);
          QCOMPARE(strobe.status().state, ConnectionState::kConnected);
          QVERIFY2(!strobe.health().warnings.empty(), tag);
          break;
        case gs::ErrorSeverity::kRejected:
          QVERIFY2(!r.ok(), tag);
          QCOMPARE(r.error().code, core::ErrorCode::kDeviceError);
          QCOMPARE(strobe.status().state, ConnectionState::kConnected);
          break;
        case gs::ErrorSeverity::kError:
        case gs::ErrorSeverity::kFatal:
          QVERIFY2(!r.ok(), tag);
          QCOMPARE(r.error().code, core::ErrorCode::kDeviceError);
          QCOMPARE(strobe.status().state, ConnectionState::kFault);
          QCOMPARE(strobe.status().reason, info.meaning);
          QVERIFY2(!strobe.status().nextStep.empty(), tag);
          QVERIFY2(!strobe.health().errors.empty(), tag);
          QCOMPARE(strobe.lightFraction(0.0, 1e-4), 0.0);
          QVERIFY(!strobe.setEnabled(true).ok());  // refused while faulted
          break;
      }
    }
  }

  void fatalLatchedAndEvents() {
    FakeGardasoft fake;
    GardasoftStrobe strobe(optionsFor(fake));
    fake.latchError(44);
    auto r = strobe.connect();
    QVERIFY(!r.ok());
    QCOMPARE(strobe.status().state, ConnectionState::kFault);
    QVERIFY(QString::fromStdString(strobe.status().reason).contains("over-temperature"));
    QVERIFY(strobe.clearFaults().ok());  // GR now clean
    QCOMPARE(strobe.status().state, ConnectionState::kConnected);

    fake.sendEvent(1, 131);
    QTest::qWait(100);
    QVERIFY(!strobe.pollStatus().ok());
    QCOMPARE(strobe.status().state, ConnectionState::kFault);
    QVERIFY(QString::fromStdString(strobe.status().reason).contains("over-current"));
    QCOMPARE(strobe.takeEvents().size(), std::size_t(1));
  }

  void silenceTimesOut() {
    FakeGardasoft fake;
    GardasoftStrobe strobe(optionsFor(fake));
    QVERIFY(strobe.connect().ok());
    fake.script("ST", FakeGardasoft::Action::kSilent);
    const auto t0 = std::chrono::steady_clock::now();
    auto r = strobe.pollStatus();
    const double dt = secondsSince(t0);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, core::ErrorCode::kTimeout);
    QVERIFY2(dt >= 0.25 && dt < 0.3 + 0.4, QByteArray::number(dt));
    QCOMPARE(strobe.status().state, ConnectionState::kFault);
    QCOMPARE(
        strobe.status().nextStep,
        std::string("check the controller's network cable and power, and its IP address in the cell file"));
    QVERIFY(strobe.connect().ok());  // a fresh connection works
    QVERIFY(strobe.pollStatus().ok());
  }

  void disconnectMidReply() {
    FakeGardasoft fake;
    GardasoftStrobe strobe(optionsFor(fake));
    QVERIFY(strobe.connect().ok());
    fake.script("RS1,", FakeGardasoft::Action::kDisconnectMidReply);
    auto r = strobe.setEnabled(true);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, core::ErrorCode::kDeviceError);
    QVERIFY(QString::fromStdString(r.error().message).contains("connection"));
    QCOMPARE(strobe.status().state, ConnectionState::kFault);
    QVERIFY(strobe.connect().ok());
    QVERIFY(strobe.setEnabled(true).ok());
    QCOMPARE(fake.connections(), 2);
  }

  void garbageAndOverlong() {
    FakeGardasoft fake;
    GardasoftStrobe strobe(optionsFor(fake));
    QVERIFY(strobe.connect().ok());
    fake.script("ST", FakeGardasoft::Action::kRaw, 0, std::string("\x01\x02\xfe garbage>", 12));
    auto r = strobe.pollStatus();
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, core::ErrorCode::kCorruptData);
    QCOMPARE(strobe.status().state, ConnectionState::kFault);
    QVERIFY(strobe.connect().ok());
    fake.script("ST", FakeGardasoft::Action::kRaw, 0, std::string(3000, 'x'));
    r = strobe.pollStatus();
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, core::ErrorCode::kCorruptData);
    QVERIFY(strobe.connect().ok());
    QVERIFY(strobe.pollStatus().ok());
  }

  void unsupportedDialectAndRefused() {
    FakeGardasoft fake;
    fake.setVersion("PP600F V12");
    GardasoftStrobe strobe(optionsFor(fake));
    auto r = strobe.connect();
    QVERIFY(!r.ok());
    QVERIFY(QString::fromStdString(r.error().message).contains("pp600"));
    QCOMPARE(strobe.status().state, ConnectionState::kFault);

    GardasoftOptions o;
    o.host = "127.0.0.1";
    o.port = 1;  // nothing listens
    GardasoftStrobe none(o);
    r = none.connect();
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, core::ErrorCode::kDeviceError);
    QCOMPARE(none.status().state, ConnectionState::kFault);
    QVERIFY(!none.status().nextStep.empty());
  }
};

QTEST_GUILESS_MAIN(TstGardasoftStrobe)
#include "tst_gardasoft_strobe.moc"
