// Truth formats parsed from small fixtures written here, malformed ones included, and the shared BSData
// labels.
#include <QtTest>

#include <fstream>

#include "core/inspection/ground_truth.h"

using namespace specscan::core;

namespace {

std::string fixture(const QTemporaryDir& dir, const char* name, const std::string& content) {
  const std::string path = dir.filePath(name).toStdString();
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

}  // namespace

class TestGroundTruth : public QObject {
  Q_OBJECT

 private slots:
  void binaryAndSoftMasks() {
    QTemporaryDir dir;
    Image m(40, 20);
    for (int y = 2; y < 6; ++y)
      for (int x = 3; x < 9; ++x) m.at8(x, y) = 255;  // region 1: 6x4
    for (int y = 10; y < 15; ++y)
      for (int x = 20; x < 30; ++x) m.at8(x, y) = 100;  // region 2: soft, 39% of full scale
    m.at8(35, 18) = 255;                                // a single-pixel region
    const std::string path = dir.filePath("m.png").toStdString();
    QVERIFY(saveImage(m.view(), path).ok());

    auto gt = loadMaskTruth(path);
    QVERIFY2(gt.ok(), gt.ok() ? "" : gt.error().toString().c_str());
    QCOMPARE(gt->width, 40);
    QCOMPARE(static_cast<int>(gt->regions.size()), 2);  // the soft one is below 0.5
    QCOMPARE(gt->regions[0].box.x0, 3.0);
    QCOMPARE(gt->regions[0].box.x1, 9.0);
    QCOMPARE(gt->regions[0].box.y1, 6.0);
    QVERIFY(gt->regions[0].contains(PointF{5.5, 3.5}));

    TruthReadOptions soft;
    soft.maskThreshold = 0.3;
    soft.maskMinAreaPx = 2;  // drops the single pixel
    auto gt2 = loadMaskTruth(path, soft);
    QVERIFY(gt2.ok());
    QCOMPARE(static_cast<int>(gt2->regions.size()), 2);
    QCOMPARE(gt2->regions[1].box.x0, 20.0);

    // 0/1 label masks are read as binary, not as "everything below threshold".
    Image labels(10, 10);
    labels.at8(4, 4) = 1;
    auto gt3 = truthFromMask(labels.view());
    QVERIFY(gt3.ok());
    QCOMPARE(static_cast<int>(gt3->regions.size()), 1);

    TruthReadOptions bad;
    bad.maskThreshold = 0.0;
    QCOMPARE(loadMaskTruth(path, bad).error().code, ErrorCode::kInvalidArgument);
  }

  void maskFileErrors() {
    QTemporaryDir dir;
    QCOMPARE(loadMaskTruth(dir.filePath("none.png").toStdString()).error().code, ErrorCode::kNotFound);
    const std::string empty = fixture(dir, "empty.png", "");
    QCOMPARE(loadMaskTruth(empty).error().code, ErrorCode::kEmpty);
    const std::string junk = fixture(dir, "junk.png", "\x89PNG\r\n\x1a\nnot really a png");
    auto r = loadMaskTruth(junk);
    QCOMPARE(r.error().code, ErrorCode::kCorruptData);
    QVERIFY(r.error().toString().find("junk.png") != std::string::npos);
  }

  void pascalVoc() {
    const std::string xml = R"(<?xml version="1.0"?>
<!-- written by hand -->
<annotation verified="no">
  <folder>x</folder><filename>a.jpg</filename>
  <size><width>640</width><height>480</height><depth>1</depth></size>
  <object><name>scratch</name><difficult>0</difficult>
    <bndbox><xmin>11</xmin><ymin>21</ymin><xmax>30</xmax><ymax>25</ymax></bndbox></object>
  <object><name>dust &amp; dirt</name><bndbox><xmin>100.5</xmin><ymin>1</ymin><xmax>101.5</xmax><ymax>2</ymax></bndbox>
  </object>
</annotation>)";
    auto gt = parseVocTruth(xml);
    QVERIFY2(gt.ok(), gt.ok() ? "" : gt.error().toString().c_str());
    QCOMPARE(gt->width, 640);
    QCOMPARE(gt->height, 480);
    QCOMPARE(static_cast<int>(gt->regions.size()), 2);
    QCOMPARE(gt->regions[0].label, std::string("scratch"));
    QCOMPARE(gt->regions[0].box.x0, 10.0);  // 1-based inclusive -> continuous
    QCOMPARE(gt->regions[0].box.x1, 30.0);
    QCOMPARE(gt->regions[1].label, std::string("dust & dirt"));

    TruthReadOptions only;
    only.labels = {"scratch"};
    QCOMPARE(static_cast<int>(parseVocTruth(xml, only)->regions.size()), 1);

    QTemporaryDir dir;
    auto fromFile = loadVocTruth(fixture(dir, "a.xml", xml));
    QVERIFY(fromFile.ok());
    QCOMPARE(static_cast<int>(fromFile->regions.size()), 2);
  }

  void pascalVocMalformed() {
    const char* cases[] = {
        "<annotation><object><bndbox><xmin>1</xmin></bndbox></object>",  // not closed
        "<annotation><object><name>a</name></object></annotation>",      // no bndbox
        "<annotation><object><bndbox><xmin>a</xmin><ymin>1</ymin><xmax>2</xmax><ymax>2</ymax>"
        "</bndbox></object></annotation>",  // not a number
        "<annotation><object><bndbox><xmin>5</xmin><ymin>1</ymin><xmax>2</xmax><ymax>2</ymax>"
        "</bndbox></object></annotation>",   // inverted
        "<annotation><a></b></annotation>",  // mismatched tags
        "<notvoc/>",                         // wrong root
        "",                                  // empty
    };
    for (const char* c : cases) {
      auto r = parseVocTruth(c);
      QVERIFY2(!r.ok(), c);
      QCOMPARE(r.error().code, ErrorCode::kCorruptData);
      QVERIFY(!r.error().message.empty());
    }
    QTemporaryDir dir;
    QCOMPARE(loadVocTruth(dir.filePath("missing.xml").toStdString()).error().code, ErrorCode::kNotFound);
  }

  void labelme() {
    const std::string json = R"({
      "version": "4.5.6", "flags": {},
      "shapes": [
        {"label": "Pitting", "points": [[10.5, 20], [20, 20], [15, 30.25]], "group_id": null,
         "shape_type": "polygon", "flags": {}},
        {"label": "Pitting", "points": [[50, 60], [40, 70]], "shape_type": "rectangle"},
        {"label": "scratch", "points": [[100, 100], [103, 104]], "shape_type": "circle"},
        {"label": "note", "points": [[1, 1], [2, 2]], "shape_type": "line"}
      ],
      "imagePath": "a.jpg", "imageData": "iVBORw0KGgo\/AAAA\u00e9", "imageHeight": 460, "imageWidth": 1130
    })";
    auto gt = parseLabelmeTruth(json);
    QVERIFY2(gt.ok(), gt.ok() ? "" : gt.error().toString().c_str());
    QCOMPARE(gt->width, 1130);
    QCOMPARE(gt->height, 460);
    QCOMPARE(static_cast<int>(gt->regions.size()), 3);  // the line has no area
    QCOMPARE(gt->regions[0].shape, TruthRegion::Shape::kPolygon);
    QCOMPARE(gt->regions[0].box.x0, 10.5);
    QCOMPARE(gt->regions[0].box.y1, 30.25);
    QVERIFY(gt->regions[0].contains(PointF{15, 24}));
    QVERIFY(!gt->regions[0].contains(PointF{11, 29}));
    QCOMPARE(gt->regions[1].box.x0, 40.0);
    QCOMPARE(gt->regions[1].box.y1, 70.0);
    QVERIFY(qAbs(gt->regions[2].box.x1 - 105.0) < 1e-9);  // radius 5

    TruthReadOptions only;
    only.labels = {"Pitting"};
    QCOMPARE(static_cast<int>(parseLabelmeTruth(json, only)->regions.size()), 2);
  }

  void labelmeMalformed() {
    const char* cases[] = {
        "{\"shapes\": [",                                                               // truncated
        "{\"shapes\": 3}",                                                              // not an array
        "{\"imageWidth\": 10}",                                                         // no shapes
        "{\"shapes\": [{\"label\": \"a\", \"points\": [[1, 2], [3]]}]}",                // bad point
        "{\"shapes\": [{\"label\": \"a\", \"points\": [[1, 2], [3, 4]]}]}",             // polygon of 2 points
        "{\"shapes\": [{\"points\": [[1,2],[3,4],[5,6]], \"shape_type\": \"blob\"}]}",  // unknown shape
        "{\"shapes\": []} trailing",
        "[1, 2]",
        "{\"a\": tru}",
        "{\"a\": \"unterminated}",
    };
    for (const char* c : cases) {
      auto r = parseLabelmeTruth(c);
      QVERIFY2(!r.ok(), c);
      QVERIFY(r.error().code == ErrorCode::kCorruptData || r.error().code == ErrorCode::kUnsupportedFormat);
    }
    auto r = parseLabelmeTruth("{\n\"shapes\": [\n  oops\n]}");
    QVERIFY(r.error().message.find("line 3") != std::string::npos);
  }

  void yolo() {
    TruthReadOptions o;
    o.imageWidth = 200;
    o.imageHeight = 100;
    auto gt = parseYoloTruth("0 0.1 0.1 0.2 0.1 0.15 0.3\n\n1 0.5 0.5 0.1 0.2\n", o);
    QVERIFY2(gt.ok(), gt.ok() ? "" : gt.error().toString().c_str());
    QCOMPARE(static_cast<int>(gt->regions.size()), 2);
    QCOMPARE(gt->regions[0].shape, TruthRegion::Shape::kPolygon);
    QVERIFY(qAbs(gt->regions[0].box.x0 - 20.0) < 1e-9);
    QVERIFY(qAbs(gt->regions[0].box.y1 - 30.0) < 1e-9);
    QCOMPARE(gt->regions[0].label, std::string("0"));
    QCOMPARE(gt->regions[1].shape, TruthRegion::Shape::kBox);  // 5 numbers: a YOLO box
    QVERIFY(qAbs(gt->regions[1].box.x0 - 90.0) < 1e-9);
    QVERIFY(qAbs(gt->regions[1].box.y1 - 60.0) < 1e-9);

    QTemporaryDir dir;
    auto empty = loadYoloTruth(fixture(dir, "e.txt", ""), o);  // empty file: defect-free
    QVERIFY(empty.ok());
    QVERIFY(empty->regions.empty());
    auto missing = loadYoloTruth(dir.filePath("absent.txt").toStdString(), o);  // missing file: defect-free
    QVERIFY(missing.ok());
    QVERIFY(missing->regions.empty());
  }

  void yoloMalformed() {
    TruthReadOptions o;
    o.imageWidth = 200;
    o.imageHeight = 100;
    for (const char* c : {"0 0.1 0.1 0.2", "0 0.1 0.1 0.2 0.1 0.3", "0 0.1 x 0.2 0.1 0.3 0.3",
                          "0 0.1 0.1 1.5 0.1 0.3 0.3", "0 0.1 0.1 0.2 0.1 0.3 0.3 0.4"}) {
      auto r = parseYoloTruth(c, o);
      QVERIFY2(!r.ok(), c);
      QCOMPARE(r.error().code, ErrorCode::kCorruptData);
    }
    QCOMPARE(parseYoloTruth("0 0.1 0.1 0.2 0.1 0.15 0.3", TruthReadOptions{}).error().code,
             ErrorCode::kInvalidArgument);
    auto r = parseYoloTruth("0 0.1 0.1 0.2 0.1 0.15 0.3\n0 0.1 0.1", o);
    QVERIFY(r.error().message.find("line 2") != std::string::npos);
  }

  void dispatchByFormat() {
    QCOMPARE(parseTruthFormat("labelme").value(), TruthFormat::kLabelme);
    QCOMPARE(parseTruthFormat("coco").error().code, ErrorCode::kInvalidArgument);
    QCOMPARE(std::string(truthFileExtension(TruthFormat::kVoc)), std::string(".xml"));
  }

  void syntheticSceneTruth() {
    SyntheticSceneOptions o;
    o.width = 512;
    o.height = 512;
    const SyntheticScene a = makeSyntheticScene(o);
    const SyntheticScene b = makeSyntheticScene(o);
    QCOMPARE(a.truth.regions.size(), b.truth.regions.size());
    QVERIFY(std::equal(a.image.row(0), a.image.row(0) + 512 * 512, b.image.row(0)));  // deterministic
    QVERIFY(!a.truth.regions.empty());
    for (const auto& r : a.truth.regions) {
      QVERIFY(r.box.x0 >= 0 && r.box.x1 <= 512 && r.box.y0 >= 0 && r.box.y1 <= 512);
      QVERIFY(r.label == "scratch" || r.label == "pit");
    }
  }

  void bsdataLabels() {
    const QString dir = QStringLiteral(SPECSCAN_SHARED_DATA_DIR "/defects/bsdata_pitting/label");
    const QStringList files = QDir(dir).entryList({"*.json"}, QDir::Files, QDir::Name);
    if (files.isEmpty()) QSKIP("BSData labels not available");
    int regions = 0;
    for (const QString& f : files) {
      auto gt = loadLabelmeTruth(QDir(dir).filePath(f).toStdString());
      QVERIFY2(gt.ok(), gt.ok() ? "" : gt.error().toString().c_str());
      QVERIFY(gt->width > 0 && gt->height > 0);
      for (const auto& r : gt->regions) {
        QCOMPARE(r.label, std::string("Pitting"));
        QVERIFY(r.box.x1 <= gt->width + 1 && r.box.y1 <= gt->height + 1);
      }
      regions += static_cast<int>(gt->regions.size());
    }
    QVERIFY(regions >= static_cast<int>(files.size()));  // every labelled image holds at least one pit
    qInfo("BSData: %d label files, %d pitting regions", static_cast<int>(files.size()), regions);
  }
};

QTEST_GUILESS_MAIN(TestGroundTruth)
#include "tst_ground_truth.moc"
